// Every shipped fleet file loads unchanged in MuJoCo's own tool, mujoco-testxml (which exits 0
// even on failure, so its output is what we read).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "support/subprocess.h"
#include "support/temp_dir.h"

namespace {

namespace fs = std::filesystem;

// Whether mujoco-testxml accepts `model`, run in a scratch folder; its output in *output.
bool Loads(const fs::path& model, std::string* output) {
  const formation::testing::TempDir dir("models_test");
  return formation::testing::MujocoTestxmlAccepts(dir.path().string(), fs::absolute(model).string(),
                                                  output);
}

TEST(ModelsTest, EveryShippedFleetLoadsInMujocoTestxml) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(FORMATION_SOURCE_DIR "/models")) {
    if (entry.path().extension() != ".xml") continue;
    std::string output;
    EXPECT_TRUE(Loads(entry.path(), &output)) << entry.path() << ":\n" << output;
    ++count;
  }
  EXPECT_GE(count, 1);
}

TEST(ModelsTest, BrokenFileIsReportedByMujocoTestxml) {
  const formation::testing::TempDir dir("models_test");
  const fs::path broken = dir.path() / "broken.xml";
  std::ofstream(broken) << "<mujoco><worldbody><geom size='x'/></worldbody></mujoco>";
  std::string output;
  EXPECT_FALSE(Loads(broken, &output)) << output;
}

}  // namespace
