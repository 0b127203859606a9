// A blow-up's message tells an overload from a numerical instability
// (sim/blow_up_diagnosis.hpp) and suggests only what can help; a time step above
// kDtWarnFraction of the Rayleigh time is warned about (docs/physics.md, section 7).
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/cli_run.hpp"
#include "sim/time_step.hpp"

namespace {

using chainscope::testing::CliTest;

class BlowUp : public CliTest {
 protected:
  // A packed 50 mm cell (125 grains at phi = 0.76), the 16 mm intruder from x = -10 mm.
  chainscope::test::CliResult jam(const std::string& args) {
    return run("simulate --set cell.width=0.05 --set cell.height=0.05 --set intruder.start=[-0.01,0] "
               "--set intruder.end=[0.01,0] --set run.relax_time=0.3 " + args + " -o " + path("run.h5"));
  }
};

// The run.dt of a suggestion "--set run.dt=X", or 0.
double suggested_dt(const std::string& err) {
  const auto at = err.find("--set run.dt=");
  return at == std::string::npos ? 0.0 : std::atof(err.c_str() + at + 13);
}

// The intruder at 10 mm/s pushes two grains into each other until run.max_overlap.
TEST_F(BlowUp, SlowJamIsAnOverload) {
  const auto r = jam("--set intruder.speed=0.01 --set run.duration=1");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("overload"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("intruder.speed"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("run.dt="), std::string::npos) << "no dt can help: " << r.err;
}

TEST_F(BlowUp, FastIntruderIsAnOverloadAtAnyTimeStep) {
  for (const char* dt : {"4e-5", "8e-7"}) {
    std::filesystem::remove(dir_ / "run.h5.part");
    const auto r = jam(std::string("--set intruder.speed=1 --set run.duration=0.02 --set run.dt=") + dt);
    EXPECT_EQ(r.exit_code, 2) << dt << ": " << r.out << r.err;
    EXPECT_NE(r.err.find("overload"), std::string::npos) << dt << ": " << r.err;
    EXPECT_EQ(r.err.find("run.dt="), std::string::npos) << dt << ": " << r.err;
  }
}

// dt = 1e-3 s is five Rayleigh times: an instability, and the dt suggested is below the
// warning fraction of t_R (2.0e-4 s for the small grains), not a quarter of 1e-3.
TEST_F(BlowUp, InstabilitySuggestsAStepBelowTheWarningFraction) {
  const auto r = jam("--set run.dt=1e-3");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("instability"), std::string::npos) << r.err;
  const double dt = suggested_dt(r.err);
  EXPECT_GT(dt, 0.0) << r.err;
  EXPECT_LE(dt, chainscope::sim::kDtWarnFraction * 1.998e-4) << r.err;
}

TEST_F(BlowUp, StepAboveTheWarningFractionIsWarnedAbout) {
  const std::string scene = two_grain_scene("[run]\nduration = 0.05\n");
  const auto warned = run("simulate " + scene + " --set run.dt=1e-4 -o " + path("a.h5"));
  EXPECT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_NE(warned.err.find("warning"), std::string::npos) << warned.err;
  EXPECT_NE(warned.err.find("Rayleigh"), std::string::npos) << warned.err;
  // Under "coulomb", whose floor has no time step in it (under "creep" 3.2e-5 s is ten creep
  // times, warned about below).
  const auto quiet = run("simulate " + scene + " --set run.dt=3.2e-5 --set basal.rule=coulomb -o " + path("b.h5"));
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("warning"), std::string::npos) << quiet.err;
}

// Under "creep" a step above the creep time is warned about with the crossing "step", and
// above the 4 creep times the dt ladder vouches for with "path" (docs/cli.md, section 2);
// "auto" stays within them.
TEST_F(BlowUp, CreepStepsTheLadderDoesNotVouchForAreWarnedAbout) {
  const std::string scene = two_grain_scene("[run]\nduration = 0.01\n");
  const auto warned = [&](const std::string& options, const char* name) {
    const auto r = run("simulate " + scene + " --set basal.rule=creep " + options + " -o " + path(name));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.err;
  };
  EXPECT_NE(warned("--set run.dt=6.4e-6", "a.h5").find("basal.creep_crossing = \"path\""), std::string::npos);
  EXPECT_EQ(warned("--set run.dt=3.2e-6", "b.h5").find("warning"), std::string::npos);
  const std::string path_crossing = "--set basal.creep_crossing=path --set run.dt=";
  EXPECT_EQ(warned(path_crossing + "1.28e-5", "c.h5").find("warning"), std::string::npos);
  const std::string beyond = warned(path_crossing + "2e-5", "d.h5");
  EXPECT_NE(beyond.find("6.25 basal.creep_time; the dt ladder vouches for \"creep\" up to 4 creep times"),
            std::string::npos)
      << beyond;
  EXPECT_EQ(warned("--set basal.rule=coulomb --set run.dt=2e-5", "e.h5").find("warning"), std::string::npos);
  // "auto" takes the step vouched for, and says so (docs/physics.md, section 7).
  const auto chosen = run("simulate " + scene + " --set basal.rule=creep " + path_crossing + "auto -o " + path("f.h5"));
  EXPECT_EQ(chosen.exit_code, 0) << chosen.err;
  EXPECT_EQ(chosen.err.find("warning"), std::string::npos) << chosen.err;
  EXPECT_NE(chosen.out.find("time step: 1.28e-05 s (auto: the largest the dt ladder vouches for"), std::string::npos)
      << chosen.out;
  const auto stable = run("simulate " + scene + " --set basal.rule=coulomb --set run.dt=auto -o " + path("g.h5"));
  EXPECT_EQ(stable.exit_code, 0) << stable.err;
  EXPECT_NE(stable.out.find("time step: 1.997e-05 s (auto: the stability choice"), std::string::npos) << stable.out;
}

}  // namespace
