#include "scene/scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/damping.h"

namespace bedlab {

namespace {
constexpr double kPi = 3.14159265358979323846;

Material parse_material(Fields f) {
  Material m;
  m.kn_N_per_m = f.number("kn_N_per_m", 0, 1e9, 1000.0, true);
  m.kt_N_per_m = f.number("kt_N_per_m", 0, 1e9, 500.0);
  m.restitution = f.number("restitution", 0, 1, 0.9, true, false);
  m.friction = f.number("friction", 0, 10, 0.1);
  m.normal_damping = f.choice("normal_damping", {"exact", "textbook"}, std::string("exact"));
  m.tangential_damping = f.number("tangential_damping", -1, 10, -1.0);
  m.damping_mass = f.choice("damping_mass", {"pair", "nominal"}, std::string("pair"));
  if (m.kt_N_per_m > m.kn_N_per_m * 10)
    f.fail("kt_N_per_m", "= " + format_number(m.kt_N_per_m) + " must not exceed 10 * kn_N_per_m");
  f.finish();
  return m;
}

ParticleSpec parse_particles(Fields f) {
  ParticleSpec p;
  p.count = f.integer("count", 1, 10'000'000);
  p.diameter_m = f.number("diameter_m", 1e-6, 0.1, std::nullopt, false, false);
  p.density_kg_per_m3 = f.number("density_kg_per_m3", 0, 1e5, 1000.0, true);
  Fields s = f.object("size_distribution");
  p.sizes.kind = s.choice("kind", {"mono", "paper", "uniform"}, std::string("paper"));
  p.sizes.min_factor = s.number("min_factor", 0.1, 1.0, 0.95);
  p.sizes.max_factor = s.number("max_factor", 1.0, 10.0, 1.05);
  if (p.sizes.kind != "mono" && p.sizes.max_factor <= p.sizes.min_factor)
    s.fail("max_factor", "must be greater than min_factor for a \"" + p.sizes.kind + "\" distribution");
  s.finish();
  p.material = parse_material(f.object("material"));
  f.finish();
  return p;
}

Packing parse_packing(Fields f, const std::string& scene_dir) {
  Packing k;
  k.kind = f.choice("kind", {"random_fill", "lattice", "hdf5"}, std::string("random_fill"));
  k.seed = static_cast<std::uint64_t>(f.integer("seed", 0, (1LL << 62), 1));
  k.fill_height_m = f.number("fill_height_m", 0, 1e3, 0.0);
  k.lattice_spacing_m = f.vec3("lattice_spacing_m", 0, 1, Vec3{0, 0, 0});
  k.initial_speed_m_per_s = f.number("initial_speed_m_per_s", 0, 100, 0.0);
  k.file = f.text("file", std::string());
  if (k.kind == "hdf5") {
    if (k.file.empty()) f.fail("file", "is required when kind = \"hdf5\"");
    std::filesystem::path p(k.file);
    if (p.is_relative() && !scene_dir.empty()) p = std::filesystem::path(scene_dir) / p;
    k.file = p.string();
  }
  f.finish();
  return k;
}

void check_fit(const Scene& s) {
  const auto& p = s.particles;
  double dmax = p.diameter_m * (p.sizes.kind == "mono" ? 1.0 : p.sizes.max_factor);
  for (int c = 0; c < 3; ++c)
    if (dmax >= s.box_m[c])
      throw InputError("particles.diameter_m", "largest diameter " + format_number(dmax) +
                                                   " m does not fit the box (domain.size_m component " +
                                                   std::to_string(c) + " = " + format_number(s.box_m[c]) + " m)");
  double height = s.packing.fill_height_m > 0 ? std::min(s.packing.fill_height_m, s.box_m.y) : s.box_m.y;
  if (s.packing.fill_height_m > s.box_m.y)
    throw InputError("packing.fill_height_m", "= " + format_number(s.packing.fill_height_m) +
                                                  " is above the box height " + format_number(s.box_m.y) + " m");
  double v_box = s.box_m.x * height * s.box_m.z;
  double v_p = p.count * kPi * std::pow(p.diameter_m, 3) / 6.0;
  // Random close packing (0.64) bounds any packing we can generate; a loose fill stays well below it.
  const double phi_max = 0.64;
  if (s.packing.kind != "hdf5" && v_p > phi_max * v_box) {
    long long n_max = static_cast<long long>(phi_max * v_box / (kPi * std::pow(p.diameter_m, 3) / 6.0));
    throw InputError("particles.count", "= " + std::to_string(p.count) + " particles cannot fit in the fill volume (" +
                                            "solid fraction " + format_number(v_p / v_box) +
                                            " > 0.64); at most " + std::to_string(n_max) + " fit");
  }
}
}  // namespace

double nominal_mass_kg(const ParticleSpec& p) { return p.density_kg_per_m3 * kPi * std::pow(p.diameter_m, 3) / 6.0; }

double collision_time_s(const ParticleSpec& p) {
  // Undamped linear spring, nominal pair: m_ij = m/2, omega = sqrt(kn / m_ij), t_c = pi / omega.
  double m_ij = 0.5 * nominal_mass_kg(p);
  double dmin = p.sizes.kind == "mono" ? 1.0 : p.sizes.min_factor;  // smallest particles collide fastest
  m_ij *= dmin * dmin * dmin;
  return kPi / std::sqrt(p.material.kn_N_per_m / m_ij);
}

double stable_dt_limit_s(const ParticleSpec& p) { return collision_time_s(p) / 5.0; }

double normal_damping_rate_per_s(const ParticleSpec& p) {
  // c_n / m_ij = 2 eta_n omega_0 for the smallest pair (damping mass "pair"); with the nominal
  // damping mass c_n is that of the nominal pair, so the rate of a smaller pair is higher by
  // (d_nominal / d_min)^1.5.
  const double dmin = p.sizes.kind == "mono" ? 1.0 : p.sizes.min_factor;
  const double omega0 = kPi / collision_time_s(p);
  const double nominal = p.material.damping_mass == "nominal" ? std::pow(dmin, -1.5) : 1.0;
  return 2 * eta_normal(p.material) * omega0 * nominal;
}

double time_step_s(const Scene& s) {
  if (s.run.dt_s > 0) return s.run.dt_s;
  const double dt = s.run.dt_fraction_of_collision_time * collision_time_s(s.particles);
  if (s.run.dt_fraction_given) return dt;  // a fraction the scene sets is used as it is
  // The default also resolves the normal dashpot: dt <= kDampingStepFraction / (2 eta_n omega_0).
  // Velocity Verlet evaluates the dashpot with the half-step velocity and the contact starts at
  // an unresolved moment inside a step; both errors scale with 2 eta_n omega_0 dt, and the
  // restitution obtained in a binary collision is off by up to ~0.9 x that (worst onset phase,
  // measured by integrating the discrete map for e = 0.05 ... 0.9, see docs/robustness.md).
  // At 0.04 the error stays below ~4 %. e = 0.05 (eta_n = 1.95 with the cut-off): dt = t_c/306;
  // e >= 0.7 (eta_n <= 0.12): t_c/20 unchanged.
  constexpr double kDampingStepFraction = 0.04;
  const double rate = normal_damping_rate_per_s(s.particles);
  return rate > 0 ? std::min(dt, kDampingStepFraction / rate) : dt;
}

Scene parse_scene(const Json& j) {
  Scene s;
  s.source = j;
  Fields root(j, "");
  s.version = static_cast<int>(root.integer("version", 1, 1000));
  if (s.version != kSceneVersion)
    root.fail("version", "= " + std::to_string(s.version) + " is a scene of another version; this bedlab reads version " +
                             std::to_string(kSceneVersion));
  s.name = root.text("name", std::string("unnamed"));
  s.description = root.text("description", std::string());
  std::string scene_dir = root.text("scene_dir", std::string());  // set by load_scene_file

  Fields dom = root.object("domain", true);
  s.box_m = dom.vec3("size_m", 1e-5, 100);
  dom.finish();

  Fields walls = root.object("walls");
  for (int k = 0; k < 6; ++k)
    s.walls.face[k] = walls.choice(Walls::kNames[k], {"wall", "open", "periodic"}, std::string("wall"));
  for (int a = 0; a < 3; ++a)
    if ((s.walls.face[2 * a] == "periodic") != (s.walls.face[2 * a + 1] == "periodic"))
      walls.fail(Walls::kNames[2 * a + 1], std::string("must be \"periodic\" too when ") + Walls::kNames[2 * a] +
                                               " is (periodic faces come in pairs)");
  walls.finish();

  s.gravity_m_per_s2 = root.vec3("gravity_m_per_s2", -1000, 1000, Vec3{0, -9.81, 0});
  s.particles = parse_particles(root.object("particles", true));
  s.packing = parse_packing(root.object("packing"), scene_dir);

  Fields fx = root.object("effects");
  s.effects.gravity = fx.boolean("gravity", true);
  s.effects.contacts = fx.boolean("contacts", true);
  s.effects.friction = fx.boolean("friction", true);
  s.effects.rotation = fx.boolean("rotation", true);
  s.effects.walls = fx.boolean("walls", true);
  s.effects.dem = fx.boolean("dem", true);
  fx.finish();

  for (int k = 0; k < 6; ++k)
    if (s.walls.face[k] == "periodic" && s.effects.dem)
      throw InputError(std::string("walls.") + Walls::kNames[k],
                       "= \"periodic\" needs effects.dem = false: the DEM has no periodic images (use it for fixed "
                       "arrays such as the periodic drag scene)");

  Fields gas = root.object("gas");
  s.gas.model = gas.choice("model", {"none", "cfd", "lbm"}, std::string("none"));
  s.gas.density_kg_per_m3 = gas.number("density_kg_per_m3", 0, 1e4, 1.14, true);
  s.gas.viscosity_Pa_s = gas.number("viscosity_Pa_s", 0, 10, 1.8e-5, true);
  s.gas.drag = gas.choice("drag", {"beetstra", "gidaspow", "difelice"}, std::string("beetstra"));
  {
    Fields inlet = gas.object("inlet");
    s.gas.inlet = parse_inlet_schedule(inlet);
  }
  if (const Json* c = gas.raw("cfd")) s.gas.cfd = *c;
  if (const Json* l = gas.raw("lbm")) s.gas.lbm = *l;
  if (!s.gas.cfd.is_object()) gas.fail("cfd", "must be a JSON object");
  if (!s.gas.lbm.is_object()) gas.fail("lbm", "must be a JSON object");
  gas.finish();
  // With a gas model the bottom face is always the gas inlet and the top face the gas outlet
  // (unless periodic); the wall kind there says what the particles do: "wall" = a distributor
  // plate / mesh the particles rest on, "open" = particles leave the box.

  Fields run = root.object("run", true);
  s.run.duration_s = run.number("duration_s", 0, 1e6, std::nullopt, true);
  s.run.dt_s = run.number("dt_s", 0, 1, 0.0);
  s.run.dt_fraction_given = run.has("dt_fraction_of_collision_time");
  s.run.dt_fraction_of_collision_time = run.number("dt_fraction_of_collision_time", 0, 0.2, 0.05, true);
  s.run.neighbour_skin_m = run.number("neighbour_skin_m", 0, 1, 0.0);
  s.run.threads = static_cast<int>(run.integer("threads", 0, 1024, 0));
  double limit = stable_dt_limit_s(s.particles);
  if (s.run.dt_s > limit)
    run.fail("dt_s", "= " + format_number(s.run.dt_s) + " s is above the stable limit " + format_number(limit) +
                         " s (collision time / 5 for kn and the smallest particle); allowed (0, " +
                         format_number(limit) + "]");
  run.finish();

  Fields out = root.object("output");
  s.output.snapshot_every_s = out.number("snapshot_every_s", 0, 1e6, 0.0);
  s.output.png_every_s = out.number("png_every_s", 0, 1e6, 0.0);
  s.output.checkpoint_every_s = out.number("checkpoint_every_s", 0, 1e6, 0.0);
  s.output.progress_every_s = out.number("progress_every_s", 0, 1e6, 1.0);
  s.output.hdf5 = out.boolean("hdf5", true);
  s.output.average_from_s = out.number("average_from_s", 0, 1e6, 0.0);
  if (s.output.average_from_s >= s.run.duration_s && s.output.average_from_s > 0)
    out.fail("average_from_s", "= " + format_number(s.output.average_from_s) + " must be below run.duration_s = " +
                                   format_number(s.run.duration_s));
  out.finish();

  root.finish();
  check_fit(s);
  return s;
}

void apply_override(Json& j, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", "\"" + assignment + "\" must look like path.to.key=value");
  std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  Json v;
  try {
    v = Json::parse(value);
  } catch (const std::exception&) {
    v = value;  // a bare word is a string
  }
  Json* node = &j;
  std::stringstream ss(path);
  std::string key, walked;
  std::vector<std::string> keys;
  while (std::getline(ss, key, '.')) keys.push_back(key);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (keys[k].empty()) throw InputError("--set", "\"" + path + "\" has an empty key");
    walked += (walked.empty() ? "" : ".") + keys[k];
    if (!node->is_object()) throw InputError("--set", "\"" + walked + "\" is not inside an object");
    if (k + 1 == keys.size()) {
      (*node)[keys[k]] = v;
    } else {
      if (!node->contains(keys[k])) (*node)[keys[k]] = Json::object();
      node = &(*node)[keys[k]];
    }
  }
}

Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError("scene", "cannot open scene file \"" + path + "\"");
  Json j;
  try {
    j = Json::parse(in, nullptr, true, /*ignore_comments=*/true);
  } catch (const Json::parse_error& e) {
    throw InputError("scene", "\"" + path + "\" is not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError("(scene)", "\"" + path + "\" must hold a JSON object");
  for (const auto& o : overrides) apply_override(j, o);
  Json with_dir = j;
  with_dir["scene_dir"] = std::filesystem::absolute(path).parent_path().string();
  return parse_scene(with_dir);  // source keeps scene_dir: a resumed run finds relative files
}

}  // namespace bedlab
