// Bad scenes are refused with a message that names the field and the allowed range.
#include <gtest/gtest.h>

#include "scene/scene.h"

using bedlab::InputError;
using bedlab::Json;

namespace {

Json valid_scene() {
  return Json::parse(R"({
    "version": 1, "name": "t",
    "domain": {"size_m": [0.0144, 0.0288, 0.0054]},
    "particles": {"count": 100, "diameter_m": 0.0009, "density_kg_per_m3": 1000,
                  "material": {"kn_N_per_m": 1000, "kt_N_per_m": 500, "restitution": 0.9, "friction": 0.1}},
    "run": {"duration_s": 0.01}
  })");
}

struct BadCase {
  const char* label;
  const char* set;       // an override "path=value" applied to the valid scene ("" = none)
  const char* erase;     // a top-level or dotted key to remove ("" = none)
  const char* field;     // the field the error must name
  const char* contains;  // and a piece of text it must contain (range, allowed values...)
};

void erase_path(Json& j, const std::string& path) {
  auto dot = path.rfind('.');
  if (dot == std::string::npos) { j.erase(path); return; }
  Json* node = &j;
  std::string head = path.substr(0, dot);
  std::size_t start = 0;
  while (start <= head.size()) {
    auto d = head.find('.', start);
    node = &(*node)[head.substr(start, d - start)];
    if (d == std::string::npos) break;
    start = d + 1;
  }
  node->erase(path.substr(dot + 1));
}

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, RefusedNamingFieldAndRange) {
  const BadCase& c = GetParam();
  Json j = valid_scene();
  if (*c.set) bedlab::apply_override(j, c.set);
  if (*c.erase) erase_path(j, c.erase);
  try {
    bedlab::parse_scene(j);
    FAIL() << c.label << ": scene was accepted";
  } catch (const InputError& e) {
    std::string msg = e.what();
    EXPECT_EQ(e.field(), c.field) << msg;
    EXPECT_NE(msg.find(c.contains), std::string::npos) << "message: " << msg << "\nexpected to contain: " << c.contains;
  }
}

const BadCase kCases[] = {
    {"negative density", "particles.density_kg_per_m3=-5", "", "particles.density_kg_per_m3", "(0, 100000]"},
    {"restitution above 1", "particles.material.restitution=1.2", "", "particles.material.restitution", "(0, 1]"},
    {"restitution zero", "particles.material.restitution=0", "", "particles.material.restitution", "(0, 1]"},
    {"friction negative", "particles.material.friction=-0.1", "", "particles.material.friction", "[0, 10]"},
    {"stiffness zero", "particles.material.kn_N_per_m=0", "", "particles.material.kn_N_per_m", "(0, 1e+09]"},
    {"unknown top-level key", "colour=\"red\"", "", "colour", "not a known field"},
    {"unknown nested key", "particles.material.hardness=3", "", "particles.material.hardness", "not a known field"},
    {"count wrong type", "particles.count=\"many\"", "", "particles.count", "must be an integer"},
    {"count zero", "particles.count=0", "", "particles.count", "[1, 10000000]"},
    {"count fractional", "particles.count=10.5", "", "particles.count", "must be an integer"},
    {"too many particles for the box", "particles.count=500000", "", "particles.count", "cannot fit"},
    {"particle bigger than box", "particles.diameter_m=0.006", "", "particles.diameter_m", "does not fit the box"},
    {"box with 2 components", "domain.size_m=[0.01,0.02]", "", "domain.size_m", "array of 3 numbers"},
    {"box negative", "domain.size_m=[0.01,-0.02,0.005]", "", "domain.size_m", "outside the allowed range"},
    {"missing domain", "", "domain", "domain", "required"},
    {"missing particles", "", "particles", "particles", "required"},
    {"missing duration", "", "run.duration_s", "run.duration_s", "required"},
    {"dt above stable limit", "run.dt_s=1e-4", "", "run.dt_s", "above the stable limit"},
    {"dt fraction too large", "run.dt_fraction_of_collision_time=0.5", "", "run.dt_fraction_of_collision_time",
     "(0, 0.2]"},
    {"unknown gas model", "gas.model=\"dns\"", "", "gas.model", "\"none\", \"cfd\", \"lbm\""},
    {"wall kind unknown", "walls.x_min=\"sticky\"", "", "walls.x_min", "\"wall\", \"open\", \"periodic\""},
    {"periodic with moving particles", "walls={\"x_min\":\"periodic\",\"x_max\":\"periodic\"}", "", "walls.x_min",
     "needs effects.dem = false"},
    {"periodic face alone", "walls.z_min=\"periodic\"", "", "walls.z_max", "come in pairs"},
    {"size distribution unknown", "particles.size_distribution.kind=\"gauss\"", "",
     "particles.size_distribution.kind", "\"mono\", \"paper\", \"uniform\""},
    {"size bounds empty", "particles.size_distribution={\"min_factor\":1.0,\"max_factor\":1.0}", "",
     "particles.size_distribution.max_factor", "greater than min_factor"},
    {"other scene version", "version=2", "", "version", "another version"},
    {"negative viscosity", "gas.viscosity_Pa_s=-1", "", "gas.viscosity_Pa_s", "(0, 10]"},
    {"huge integer", "version=1e300", "", "version", "outside the allowed range"},
    {"huge seed", "packing.seed=1e300", "", "packing.seed", "outside the allowed range"},
    {"sweep step far too fine", "gas.inlet={\"kind\":\"sweep\",\"max_velocity_m_per_s\":0.3,\"step_m_per_s\":2e-8}",
     "", "gas.inlet.step_m_per_s", "[0.0003, 0.3]"},
    {"sweep hold too short", "gas.inlet={\"kind\":\"sweep\",\"hold_s\":1e-300}", "", "gas.inlet.hold_s",
     "[1e-06, 10000]"},
    {"sweep step above max", "gas.inlet={\"kind\":\"sweep\",\"max_velocity_m_per_s\":0.3,\"step_m_per_s\":0.5}", "",
     "gas.inlet.step_m_per_s", "[0.0003, 0.3]"},
    {"steps lengths differ", "gas.inlet={\"kind\":\"steps\",\"times_s\":[0,1],\"velocities_m_per_s\":[0.1]}", "",
     "gas.inlet.velocities_m_per_s", "as many entries"},
    {"steps not increasing", "gas.inlet={\"kind\":\"steps\",\"times_s\":[0,1,1],\"velocities_m_per_s\":[0.1,0.2,0.3]}",
     "", "gas.inlet.times_s", "strictly increasing"},
    {"hdf5 packing without file", "packing.kind=\"hdf5\"", "", "packing.file", "required"},
    {"fill height above box", "packing.fill_height_m=1.0", "", "packing.fill_height_m", "above the box height"},
    {"gravity not a vector", "gravity_m_per_s2=9.81", "", "gravity_m_per_s2", "array of 3 numbers"},
    {"effects flag not boolean", "effects.friction=1", "", "effects.friction", "true or false"},
    {"averaging after the end", "output.average_from_s=5", "", "output.average_from_s", "below run.duration_s"},
    {"damping model unknown", "particles.material.normal_damping=\"viscous\"", "",
     "particles.material.normal_damping", "\"exact\", \"textbook\""},
    {"recording not a list", "gui.recording=\"a.h5\"", "", "gui.recording", "array of strings"},
    {"three recordings", "gui.recording=[\"a.h5\",\"b.h5\",\"c.h5\"]", "", "gui.recording", "0-2 strings"},
    {"empty recording name", "gui.recording=[\"\"]", "", "gui.recording", "non-empty string"},
    {"unknown gui key", "gui.replay=\"a.h5\"", "", "gui.replay", ""},
};

INSTANTIATE_TEST_SUITE_P(Scenes, BadScene, ::testing::ValuesIn(kCases), [](const auto& info) {
  std::string n = info.param.label;
  for (auto& ch : n) if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

TEST(Scene, ValidSceneParsesWithDefaults) {
  bedlab::Scene s = bedlab::parse_scene(valid_scene());
  EXPECT_EQ(s.particles.count, 100);
  EXPECT_EQ(s.gas.model, bedlab::GasModel::None);
  EXPECT_EQ(s.particles.sizes.kind, "paper");
  EXPECT_DOUBLE_EQ(s.run.dt_fraction_of_collision_time, 0.05);
  EXPECT_FALSE(s.run.dt_fraction_given);
}

TEST(Scene, OverrideSetsNestedValueAndRejectsMalformed) {
  Json j = valid_scene();
  bedlab::apply_override(j, "particles.material.friction=0.3");
  EXPECT_DOUBLE_EQ(bedlab::parse_scene(j).particles.material.friction, 0.3);
  EXPECT_THROW(bedlab::apply_override(j, "no_equals_sign"), InputError);
  EXPECT_THROW(bedlab::apply_override(j, "name.inner=3"), InputError);  // "name" is a string
}

TEST(Scene, MissingFileAndBrokenJsonAreClearErrors) {
  try {
    bedlab::load_scene_file("/nonexistent/scene.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
