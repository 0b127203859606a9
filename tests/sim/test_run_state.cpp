// The state file (sim/run_state.hpp): a world written at a checkpoint and restored into a
// new World holds every member that carries over between blocks of steps to the last bit,
// and goes on to the same steps as the world it was taken from, with sleepers, wake-ups
// and contact events; a file that is not a state file is refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <random>

#include "common/folder_test.hpp"
#include "common/test_scenes.hpp"
#include "sim/model/errors.hpp"
#include "sim/run_state.hpp"
#include "sim/world.hpp"

namespace chainscope {
namespace {

namespace fs = std::filesystem;
using sim::GrainInit;
using sim::Scene;
using sim::World;

// Every member that visit_state() names, as bytes, by path.
class StateBytes {
 public:
  void enter(const char* group) { prefix_.push_back(prefix_.empty() ? group : prefix_.back() + "/" + group); }
  void leave() { prefix_.pop_back(); }
  template <class T>
  void operator()(const char* name, T& value) {
    const std::string key = (prefix_.empty() ? "" : prefix_.back() + "/") + name;
    std::vector<unsigned char>& out = bytes_[key];
    if constexpr (requires { value.data(); value.size(); }) {
      const auto* p = reinterpret_cast<const unsigned char*>(value.data());
      out.assign(p, p + value.size() * sizeof(*value.data()));
    } else {
      const auto* p = reinterpret_cast<const unsigned char*>(&value);
      out.assign(p, p + sizeof value);
    }
  }
  const std::map<std::string, std::vector<unsigned char>>& bytes() const { return bytes_; }

 private:
  std::vector<std::string> prefix_;
  std::map<std::string, std::vector<unsigned char>> bytes_;
};

std::map<std::string, std::vector<unsigned char>> state_of(World& w) {
  StateBytes v;
  w.visit_state(v);
  return v.bytes();
}

void expect_same_state(World& a, World& b) {
  const auto sa = state_of(a), sb = state_of(b);
  ASSERT_EQ(sa.size(), sb.size());
  for (const auto& [name, bytes] : sa) EXPECT_TRUE(bytes == sb.at(name)) << name << " differs";
}

// A sparse random packing around an intruder driven through it at 0.1 m/s, on a floor
// with friction, sleeping on: grains fall asleep and are woken.
Scene checkpoint_scene() {
  Scene s = testing::isolated_scene(0.08);
  s.basal.scale = 1.0;
  s.basal.rule = sim::BasalRule::kCoulomb;
  s.speed.sleep_delay = 2e-4;
  s.intruder.enabled = true;
  s.intruder.start = {-0.03, 0.0};
  s.intruder.end = {0.03, 0.0};
  s.intruder.speed = 0.1;
  return s;
}

using RunState = chainscope::testing::FolderTest;

// Checkpoints `scene` after 20 blocks of steps, restores it on two threads and steps both on.
void expect_checkpoint_continues(const Scene& scene, const fs::path& dir) {
  const double dt = 3.2e-6;
  World a(scene, testing::sparse_grains(120, 0.036, 11), dt);
  a.set_intruder_moving(true);
  a.initialize(true);
  for (int block = 0; block < 20; ++block) {
    a.advance(1024, block % 4 == 3);
    ASSERT_FALSE(a.blow_up().detected);
    a.clear_events();
  }
  ASSERT_GT(a.asleep_count(), 0u) << "the test means something only with sleepers";

  sim::RunCheckpoint c;
  c.run_id = "0123456789abcdef";
  c.scene_toml = "[cell]\n";
  c.chainscope_version = "test";
  c.progress.next_step = a.step_index() + 1;
  c.progress.drag_sum = 0.125;
  c.rows = {{"frames/time", "drag/time"}, {3, 7}};
  const fs::path file = dir / "run.h5.state";
  sim::write_run_state(file, c, a);
  EXPECT_FALSE(fs::exists(dir / "run.h5.state.tmp"));

  const sim::RunStateFile state(file);
  EXPECT_EQ(state.checkpoint().run_id, c.run_id);
  EXPECT_EQ(state.checkpoint().scene_toml, c.scene_toml);
  EXPECT_EQ(state.checkpoint().progress.next_step, c.progress.next_step);
  EXPECT_EQ(state.checkpoint().progress.drag_sum, 0.125);
  EXPECT_EQ(state.checkpoint().rows.names, c.rows.names);
  EXPECT_EQ(state.checkpoint().rows.counts, c.rows.counts);
  const std::vector<GrainInit> grains = state.grains();
  ASSERT_EQ(grains.size(), a.grains().size());
  World b(scene, grains, dt);
  b.set_threading({2, 1});  // another thread count, its parallel paths on this small scene
  state.restore(b);
  expect_same_state(a, b);

  std::int64_t events = 0, wakes_before = a.wake_count();
  for (int block = 0; block < 30; ++block) {
    const bool record = block % 3 == 2;
    a.advance(1024, record);
    b.advance(1024, record);
    ASSERT_EQ(a.events().size(), b.events().size()) << "block " << block;
    for (std::size_t e = 0; e < a.events().size(); ++e) {
      EXPECT_EQ(a.events()[e].step, b.events()[e].step);
      EXPECT_EQ(a.events()[e].body_a, b.events()[e].body_a);
      EXPECT_EQ(a.events()[e].body_b, b.events()[e].body_b);
    }
    events += static_cast<std::int64_t>(a.events().size());
    a.clear_events();
    b.clear_events();
  }
  expect_same_state(a, b);
  EXPECT_GT(events, 0);
  EXPECT_GT(a.wake_count(), wakes_before) << "the test means something only with wake-ups after the checkpoint";
}

TEST_F(RunState, RestoredWorldHoldsEveryMemberAndStepsOnToTheLastBit) { expect_checkpoint_continues(checkpoint_scene(), dir_); }

// A spring-driven intruder carries its own motion (position, velocity, acceleration along
// its path) across the checkpoint.
TEST_F(RunState, RestoredWorldWithASpringDrivenIntruderStepsOnToTheLastBit) {
  Scene scene = checkpoint_scene();
  scene.intruder.drive = sim::IntruderDrive::kSpring;
  scene.intruder.spring_stiffness = 20.0;
  expect_checkpoint_continues(scene, dir_);
}

// "creep" along the path reads the last step's force and whether the grain was stopped
// (docs/physics.md, section 6.3): both cross the checkpoint.
TEST_F(RunState, RestoredWorldUnderCreepAlongThePathStepsOnToTheLastBit) {
  Scene scene = checkpoint_scene();
  scene.basal.rule = sim::BasalRule::kCreep;
  scene.basal.creep_crossing = sim::CreepCrossing::kPath;
  expect_checkpoint_continues(scene, dir_);
}

TEST_F(RunState, AFileThatIsNotAStateFileIsRefusedByName) {
  const fs::path missing = dir_ / "none.state";
  try {
    sim::RunStateFile s(missing);
    FAIL() << "a missing state file was read";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("none.state"), std::string::npos) << e.what();
  }
  const fs::path text = dir_ / "text.state";
  std::ofstream(text) << "not a state file\n";
  EXPECT_THROW(sim::RunStateFile s(text), sim::InputError);

  // A checkpoint whose grain arrays disagree cannot restore a world.
  const Scene scene = checkpoint_scene();
  World a(scene, testing::sparse_grains(20, 0.036, 11), 3.2e-6);
  a.initialize(true);
  a.grains().vx.pop_back();
  sim::RunCheckpoint c;
  const fs::path bad = dir_ / "bad.state";
  sim::write_run_state(bad, c, a);
  const sim::RunStateFile state(bad);
  World b(scene, state.grains(), 3.2e-6);
  EXPECT_THROW(state.restore(b), sim::InputError);
}

}  // namespace
}  // namespace chainscope
