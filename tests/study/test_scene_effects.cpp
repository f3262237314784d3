// Simulate only what the scene calls for: the built effect list of every shipped scene
// (resources/scenes/*.json), from the planner `scene explain` prints, against the list read off
// each scene's switches by hand (registry order: gravity, friction, rotation, contacts, walls,
// gas:cfd, drag:<law>, gas:lbm). A new shipped scene without an entry here fails the test.
// And `scene explain` through the real binary: every built effect gets a cost line after a run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/effect_list.h"
#include "scene/scene.h"

using namespace bedlab;

namespace {
using List = std::vector<std::string>;
const List kDem{"gravity", "friction", "rotation", "contacts", "walls"};
List plus(List a, const List& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::map<std::string, List>& expected() {
  static const std::map<std::string, List> m{
      {"demo-settle", kDem},                                     // all DEM switches on, no gas
      {"paper-table1-settle", kDem},                             // same, 6144 particles
      {"paper-cfd-dem-bubbling", plus(kDem, {"gas:cfd", "drag:beetstra"})},
      {"paper-cfd-dem-sweep", plus(kDem, {"gas:cfd", "drag:beetstra"})},
      {"teach-bubbles", plus(kDem, {"gas:cfd", "drag:beetstra"})},
      {"teach-bubbles-no-slip", plus(kDem, {"gas:cfd", "drag:beetstra"})},
      {"demo-bubbling", plus(kDem, {"gas:cfd", "drag:beetstra"})},  // the default demo: a CFD-DEM bubbling bed
      {"paper-lbm-dem-bubbling", plus(kDem, {"gas:lbm"})},
      {"paper-wide-lbm-dem", plus(kDem, {"gas:lbm"})},         // the Table 1 bed ten times wider
      {"table1-half-settle", kDem},                              // the half Table 1 bed, no gas
      {"table1-half-cfd-dem", plus(kDem, {"gas:cfd", "drag:beetstra"})},
      {"table1-half-lbm-dem", plus(kDem, {"gas:lbm"})},
      {"teach-convection", plus(kDem, {"gas:lbm"})},
      {"paper-lbm-dem-packed", {"gas:lbm"}},  // effects.dem = false: a frozen bed, gas only
      {"periodic-array", {"gas:lbm"}},        // every DEM switch off, one fixed sphere
  };
  return m;
}
}  // namespace

TEST(ShippedSceneEffects, BuiltListMatchesTheScene) {
  namespace fs = std::filesystem;
  int n = 0;
  for (const auto& e : fs::directory_iterator(BEDLAB_SCENES_DIR)) {
    if (e.path().extension() != ".json") continue;
    const std::string stem = e.path().stem().string();
    SCOPED_TRACE(stem);
    ++n;
    auto it = expected().find(stem);
    ASSERT_NE(it, expected().end()) << "shipped scene " << stem << " has no expected effect list here";
    List built;
    for (const auto& p : plan_effects(load_scene_file(e.path().string())))
      if (p.built) built.push_back(p.name);
    EXPECT_EQ(built, it->second);
  }
  EXPECT_EQ(n, int(expected().size()));
}

TEST(ShippedSceneEffects, ExplainReportsCostOfEveryBuiltEffect) {
  const std::string cmd = std::string(BEDLAB_CLI) + " scene explain " + BEDLAB_SCENES_DIR +
                          "/teach-bubbles.json --steps 100 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t k = fread(buf, 1, sizeof buf, p)) out.append(buf, k);
  const int st = pclose(p);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << out;
  std::printf("%s", out.c_str());
  const auto cost = out.find("cost after 100 steps");
  ASSERT_NE(cost, std::string::npos) << out;
  // Objects of their own (friction and rotation are kernel variants, the drag law is the gas
  // model's closure, none of them an object): a cost line each.
  EXPECT_NE(out.find("[built] drag:beetstra"), std::string::npos) << out;
  double percent = 0;
  for (const char* e : {"gravity", "contacts", "walls", "gas:cfd", "integration"}) {
    const auto at = out.find(std::string("  ") + e + " ", cost);
    ASSERT_NE(at, std::string::npos) << e << "\n" << out;
    double ms = -1, pc = -1;
    ASSERT_EQ(std::sscanf(out.c_str() + at + 2 + std::string(e).size(), " %lf ms/step %lf", &ms, &pc), 2) << e;
    EXPECT_GE(ms, 0) << e;
    percent += pc;
  }
  // The parts add up to the whole wall time (integration = the rest): 100 % within print rounding.
  EXPECT_NEAR(percent, 100, 0.5);
  // Effects the scene does not call for are listed as off, with the reason.
  EXPECT_NE(out.find("[ off ] gas:lbm"), std::string::npos) << out;
}
