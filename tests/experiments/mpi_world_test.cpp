// MpiWorld (experiments/mpi_world.hpp) outside mpirun: the singleton world, where every
// collective is the identity, and the launcher detection that decides whether MPI starts.
#include "experiments/mpi_world.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace {

// Sets an environment variable for its lifetime, restoring the old value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    value ? setenv(name, value, 1) : unsetenv(name);
  }
  ~ScopedEnv() { old_ ? setenv(name_, old_->c_str(), 1) : unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(MpiWorld, WithoutALauncherTheWorldIsOneRankAndCollectivesAreTheIdentity) {
  const ScopedEnv a("OMPI_COMM_WORLD_SIZE", nullptr), b("PMI_SIZE", nullptr), c("PMIX_RANK", nullptr);
  EXPECT_EQ(sd::LaunchedWorldSize(), 1);
  int argc = 1;
  char arg0[] = "sumodrive";
  char* args[] = {arg0, nullptr};
  char** argv = args;
  sd::MpiWorld& w = sd::InitMpiWorld("batch", &argc, &argv);  // no launcher: MPI not started
  EXPECT_EQ(w.rank(), 0);
  EXPECT_EQ(w.size(), 1);
  EXPECT_TRUE(w.root());
  EXPECT_FALSE(w.distributed());
  EXPECT_EQ(w.AllGather("abc"), std::vector<std::string>{"abc"});
  EXPECT_EQ(w.Broadcast("xyz"), "xyz");
  std::vector<float> f = {1.5f, -2.f};
  w.AllReduceSum(f);
  EXPECT_EQ(f, (std::vector<float>{1.5f, -2.f}));
  w.Barrier();
  w.Finalize();
}

TEST(MpiWorld, TheLauncherIsRecognisedByItsEnvironment) {
  const ScopedEnv b("PMI_SIZE", nullptr), c("PMIX_RANK", nullptr);
  {
    const ScopedEnv a("OMPI_COMM_WORLD_SIZE", "4");
    EXPECT_EQ(sd::LaunchedWorldSize(), 4);
  }
  {
    const ScopedEnv a("OMPI_COMM_WORLD_SIZE", nullptr), p("PMI_SIZE", "3");
    EXPECT_EQ(sd::LaunchedWorldSize(), 3);
  }
  {
    const ScopedEnv a("OMPI_COMM_WORLD_SIZE", nullptr), p("PMIX_RANK", "0");
    EXPECT_EQ(sd::LaunchedWorldSize(), 0);  // launched; the size comes from MPI_Init
  }
}

TEST(MpiWorld, OtherSubcommandsNeverStartMpiEvenUnderALauncher) {
  const ScopedEnv a("OMPI_COMM_WORLD_SIZE", "2");
  int argc = 1;
  char arg0[] = "sumodrive";
  char* args[] = {arg0, nullptr};
  char** argv = args;
  // batch-worker and ppo-worker inherit the launcher's environment from their rank.
  for (const char* cmd : {"batch-worker", "ppo-worker", "render-bev", "bench"})
    EXPECT_EQ(sd::InitMpiWorld(cmd, &argc, &argv).size(), 1) << cmd;
}

}  // namespace

namespace {

// A study rank's cells must not see the launcher's variables (they would start as more ranks).
TEST(MpiWorld, ChildEnvironmentDropsTheLaunchersVariablesOnly) {
  const ScopedEnv a("OMPI_COMM_WORLD_SIZE", "2"), b("PMI_SIZE", "2"), c("PMIX_RANK", "1"),
      keep("SD_TEST_KEEP_ME", "yes");
  const std::vector<std::string> env = sd::EnvironmentWithoutLauncher();
  bool kept = false;
  for (const std::string& e : env) {
    EXPECT_NE(e.rfind("OMPI_", 0), 0u) << e;
    EXPECT_NE(e.rfind("PMIX_", 0), 0u) << e;
    EXPECT_NE(e.rfind("PMI_", 0), 0u) << e;
    kept = kept || e == "SD_TEST_KEEP_ME=yes";
  }
  EXPECT_TRUE(kept);
  EXPECT_EQ(std::getenv("OMPI_COMM_WORLD_SIZE"), std::string("2"));  // this process is untouched
}

}  // namespace
