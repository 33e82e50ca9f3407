// Every shipped fleet file loads unchanged in MuJoCo's own tool, mujoco-testxml (which exits 0
// even on failure, so its output is what we read).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "subprocess.h"

namespace {

namespace fs = std::filesystem;

std::string TestXml(const fs::path& model) {
  const fs::path dir = fs::temp_directory_path() / ("models_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);  // mujoco-testxml writes its copies into the working directory
  const std::string output =
      formation::testing::Shell("cd '" + dir.string() + "' && mujoco-testxml '" +
                                fs::absolute(model).string() + "'")
          .output;
  fs::remove_all(dir);
  return output;
}

bool Loads(const std::string& output) {
  return output.find("Comparison of original and saved model") != std::string::npos &&
         output.find("Error") == std::string::npos;
}

TEST(ModelsTest, EveryShippedFleetLoadsInMujocoTestxml) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(FORMATION_SOURCE_DIR "/models")) {
    if (entry.path().extension() != ".xml") continue;
    const std::string output = TestXml(entry.path());
    EXPECT_TRUE(Loads(output)) << entry.path() << ":\n" << output;
    ++count;
  }
  EXPECT_GE(count, 1);
}

TEST(ModelsTest, BrokenFileIsReportedByMujocoTestxml) {
  const fs::path broken = fs::temp_directory_path() / "models_test_broken.xml";
  std::ofstream(broken) << "<mujoco><worldbody><geom size='x'/></worldbody></mujoco>";
  EXPECT_FALSE(Loads(TestXml(broken)));
  fs::remove(broken);
}

}  // namespace
