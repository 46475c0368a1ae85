// SPDX-License-Identifier: GPL-2.0-or-later
// The shared test helpers must do what they say, and the peer check must be able to fail.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <optional>
#include <string>

#include "tests/support/icosphere.h"
#include "tests/support/net.h"
#include "tests/support/paths.h"
#include "tests/support/peers.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

namespace ae::test {
namespace {

using namespace std::chrono_literals;

class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_{name} {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

void require_a_missing_peer() { AE_REQUIRE_PEER_IF(false, "no-such-peer"); }

TEST(SupportPeers, InCiReadsTheCiVariable) {
  {
    ScopedEnv ci{"CI", "true"};
    EXPECT_TRUE(in_ci());
  }
  {
    ScopedEnv ci{"CI", "false"};
    EXPECT_FALSE(in_ci());
  }
  ScopedEnv ci{"CI", nullptr};
  EXPECT_FALSE(in_ci());
}

TEST(SupportPeers, AMissingPeerFailsUnderCi) {
  ScopedEnv ci{"CI", "true"};
  EXPECT_FATAL_FAILURE(require_a_missing_peer(), "no-such-peer is missing; under CI=true");
}

TEST(SupportProcess, FindsProgramsOnPathAndNotOthers) {
  EXPECT_TRUE(have_program("sh"));
  EXPECT_FALSE(have_program("ae-no-such-program-here"));
  EXPECT_FALSE(have_program(""));
  EXPECT_EQ(find_program("/bin/sh"), std::filesystem::path("/bin/sh"));
}

TEST(SupportProcess, RunCommandCapturesOutputAndExitCode) {
  const auto r = run_command("printf out; printf err >&2; exit 3");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.output, "outerr");
  const auto quiet = run_command("printf out; printf err >&2", Stderr::discard);
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(quiet.output, "out");
  EXPECT_EQ(run_command("printf %s " + quote("it's")).output, "it's");
}

TEST(SupportProcess, ChildIsBoundedAndReaped) {
  TempDir dir;
  const auto done = run({"sh", "-c", "echo hi; exit 4"}, dir.path(), "done", 5s);
  ASSERT_TRUE(done.code.has_value());
  EXPECT_EQ(*done.code, 4);
  EXPECT_EQ(done.out, "hi\n");
  const auto hung = run({"sleep", "30"}, dir.path(), "hung", 200ms);
  EXPECT_FALSE(hung.code.has_value()) << "a run past its timeout is killed and says so";
  Child sleeper{{"sleep", "30"}};
  EXPECT_TRUE(sleeper.running());
  EXPECT_EQ(sleeper.stop(SIGTERM, 2s), 128 + SIGTERM);
  sleeper.start();  // restart with the same arguments
  EXPECT_TRUE(sleeper.running());
  sleeper.kill();
  EXPECT_FALSE(sleeper.running());
}

TEST(SupportNet, FreePortIsFreeAndNothingListens) {
  const int port = free_tcp_port();
  ASSERT_GT(port, 0);
  EXPECT_FALSE(tcp_port_open(port));
  EXPECT_FALSE(wait_for_port(port, 50ms));
}

TEST(SupportPaths, EnvironmentWinsOverTheCompiledInFolders) {
  EXPECT_TRUE(std::filesystem::exists(source_path("CMakeLists.txt"))) << source_dir();
  ScopedEnv src{"AE_SOURCE_DIR", "/somewhere"};
  EXPECT_EQ(source_path("configs"), std::filesystem::path("/somewhere/configs"));
  ScopedEnv bin{"AE_BIN_DIR", "/bin-dir"};
  EXPECT_EQ(executable("edutainer"), std::filesystem::path("/bin-dir/edutainer"));
}

TEST(SupportIcosphere, VerticesLieOnTheSphere) {
  const auto m = icosphere(2, 5.0, {1, 2, 3});
  EXPECT_EQ(m.triangles.size(), 20u * 16u);
  for (const auto& p : m.positions) {
    const double dx = p[0] - 1.0, dy = p[1] - 2.0, dz = p[2] - 3.0;
    EXPECT_NEAR(std::sqrt(dx * dx + dy * dy + dz * dz), 5.0, 1e-5);
  }
}

}  // namespace
}  // namespace ae::test
