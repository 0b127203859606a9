// What the simulator emits and the run file stores (docs/run_file.md): bodies, frames,
// contacts, drag samples, contact events. Frame data is float32 exactly as stored, so an
// analysis sees the same numbers in-situ and when it replays a run file.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace chainscope::sim {

// body_b of a wall contact (docs/run_file.md, section 1.5).
enum WallId : std::int32_t { kWallLeft = -1, kWallRight = -2, kWallBottom = -3, kWallTop = -4 };
// "left", "right", "bottom", "top" for a WallId; "" for anything else.
inline const char* wall_name(std::int32_t id) {
  constexpr const char* kNames[] = {"left", "right", "bottom", "top"};
  return id <= -1 && id >= -4 ? kNames[-1 - id] : "";
}

enum class BodyKind : std::uint8_t { kGrain = 0, kIntruder = 1 };

// Static description of the bodies: N grains, then the intruder at index N (if enabled).
struct Bodies {
  std::vector<double> radius;      // m
  std::vector<double> mass;        // kg
  std::vector<std::uint8_t> kind;  // BodyKind
  std::size_t grain_count() const;
  std::size_t size() const { return radius.size(); }
  // Index of the intruder, or -1 if the scene has none.
  std::int64_t intruder_index() const;
};

struct WallBox {
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;  // m
};

// One contact of a frame. The force is the one body_a exerts on body_b:
// F = normal_force * normal + tangential_force * t with t = (-n_y, n_x).
struct ContactRecord {
  std::uint32_t body_a = 0;
  std::int32_t body_b = 0;       // body index, or a WallId
  float normal_force = 0.0f;     // N, >= 0 (the damped Hertz force, clamped at 0 for output)
  float tangential_force = 0.0f; // N, signed along t
  float normal[2] = {0.0f, 0.0f};  // unit, from a towards b
  float point[2] = {0.0f, 0.0f};   // m
};

struct Frame {
  std::size_t index = 0;  // frame number in the run
  double time = 0.0;      // s; 0 = end of relaxation
  std::int64_t step = 0;
  std::vector<float> position;          // [B][2], m
  std::vector<float> velocity;          // [B][2], m/s
  std::vector<float> angle;             // [B], rad
  std::vector<float> angular_velocity;  // [B], rad/s
  std::vector<ContactRecord> contacts;
  // The intruder's state, stored whatever output.frames says (docs/run_file.md, section
  // 1.4): centre (m), velocity (m/s), and the force of its drive along the path (N). Zero
  // without an intruder.
  std::array<double, 2> intruder_position{}, intruder_velocity{};
  double intruder_drive_force = 0.0;
  std::size_t body_count() const { return angle.size(); }
};

// Drag on the intruder over one sample interval (docs/run_file.md, section 1.6).
struct DragSample {
  double time = 0.0;  // s, end of the interval
  double force[2] = {0.0, 0.0};  // N, mean of the resultant of grain forces on the intruder
  double force_max = 0.0;        // N, largest magnitude within the interval
};

enum class ContactEventKind : std::uint8_t { kMade = 1, kBroken = 2 };

struct ContactEvent {
  double time = 0.0;
  std::int64_t step = 0;
  ContactEventKind kind = ContactEventKind::kMade;
  std::uint32_t body_a = 0;
  std::int32_t body_b = 0;
};

}  // namespace chainscope::sim
