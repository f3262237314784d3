#include "scene/scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace bedlab {

namespace {
// The one table of the gas models' spellings: scene file (gas.model) and Frame::method.
struct GasModelNames {
  GasModel model;
  const char* name;
  const char* method;
};
constexpr GasModelNames kGasModels[] = {
    {GasModel::None, "none", "dem"}, {GasModel::Cfd, "cfd", "cfd-dem"}, {GasModel::Lbm, "lbm", "lbm-dem"}};

const GasModelNames& names_of(GasModel m) {
  for (const GasModelNames& g : kGasModels)
    if (g.model == m) return g;
  return kGasModels[0];
}

Material parse_material(Fields f) {
  Material m;
  f.doc("normal spring stiffness k_n, N/m");
  m.kn_N_per_m = f.number("kn_N_per_m", 0, 1e9, 1000.0, true);
  f.doc("tangential spring stiffness k_t, N/m (at most 10 k_n)");
  m.kt_N_per_m = f.number("kt_N_per_m", 0, 1e9, 500.0);
  f.doc("coefficient of restitution of a binary collision; sets the normal damping ratio eta_n");
  m.restitution = f.number("restitution", 0, 1, 0.9, true, false);
  f.doc("Coulomb friction coefficient mu (0: no tangential force)");
  m.friction = f.number("friction", 0, 10, 0.1);
  f.doc("how eta_n follows from the restitution: exact (a collision with the max(0, ...) force cut-off rebounds with "
        "e) or textbook (-ln e / sqrt(pi^2 + ln^2 e))");
  m.normal_damping = f.choice("normal_damping", {"exact", "textbook"}, std::string("exact"));
  f.doc("tangential damping ratio eta_t; negative: the same as eta_n");
  m.tangential_damping = f.number("tangential_damping", -1, 10, -1.0);
  f.doc("mass in the damping term: pair (m_ij of the two particles) or nominal (that of the nominal pair)");
  m.damping_mass = f.choice("damping_mass", {"pair", "nominal"}, std::string("pair"));
  if (m.kt_N_per_m > m.kn_N_per_m * 10)
    f.fail("kt_N_per_m", "= " + format_number(m.kt_N_per_m) + " must not exceed 10 * kn_N_per_m");
  f.finish();
  return m;
}

ParticleSpec parse_particles(Fields f) {
  ParticleSpec p;
  f.doc("number of particles");
  p.count = f.integer("count", 1, 10'000'000);
  f.doc("nominal particle diameter d, m");
  p.diameter_m = f.number("diameter_m", 1e-6, 0.1, std::nullopt, false, false);
  f.doc("particle density, kg/m^3");
  p.density_kg_per_m3 = f.number("density_kg_per_m3", 0, 1e5, 1000.0, true);
  f.doc("particle sizes around the nominal diameter");
  Fields s = f.object("size_distribution");
  s.doc("mono: every particle has d; paper: P(d) ~ 1/d^3 between the bounds (the seed's); uniform: d uniform between "
        "the bounds");
  p.sizes.kind = s.choice("kind", {"mono", "paper", "uniform"}, std::string("paper"));
  s.doc("smallest diameter / d");
  p.sizes.min_factor = s.number("min_factor", 0.1, 1.0, 0.95);
  s.doc("largest diameter / d (above min_factor unless mono)");
  p.sizes.max_factor = s.number("max_factor", 1.0, 10.0, 1.05);
  if (p.sizes.kind != "mono" && p.sizes.max_factor <= p.sizes.min_factor)
    s.fail("max_factor", "must be greater than min_factor for a \"" + p.sizes.kind + "\" distribution");
  s.finish();
  f.doc("contact law: linear spring-dashpot with Coulomb friction");
  p.material = parse_material(f.object("material"));
  f.finish();
  return p;
}

Packing parse_packing(Fields f, const std::string& scene_dir) {
  Packing k;
  f.doc("random_fill: random non-overlapping positions; lattice: regular sites; hdf5: the last snapshot of a bedlab "
        "output file");
  k.kind = f.choice("kind", {"random_fill", "lattice", "hdf5"}, std::string("random_fill"));
  f.doc("random seed of the packing");
  k.seed = static_cast<std::uint64_t>(f.integer("seed", 0, (1LL << 62), 1));
  f.doc("random_fill: particles are placed below this height, m (0: the whole box)");
  k.fill_height_m = f.number("fill_height_m", 0, 1e3, 0.0);
  f.doc("lattice: site spacing per axis, m (0: derived from the diameter)");
  k.lattice_spacing_m = f.vec3("lattice_spacing_m", 0, 1, Vec3{0, 0, 0});
  f.doc("initial velocity components drawn uniformly in [-v, v], m/s");
  k.initial_speed_m_per_s = f.number("initial_speed_m_per_s", 0, 100, 0.0);
  f.doc("hdf5: the bedlab output file (relative to the scene file) whose last snapshot seeds the run");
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
  double v_p = p.count * std::numbers::pi * std::pow(p.diameter_m, 3) / 6.0;
  // Random close packing (0.64) bounds any packing we can generate; a loose fill stays well below it.
  const double phi_max = 0.64;
  if (s.packing.kind != "hdf5" && v_p > phi_max * v_box) {
    long long n_max = static_cast<long long>(phi_max * v_box / (std::numbers::pi * std::pow(p.diameter_m, 3) / 6.0));
    throw InputError("particles.count", "= " + std::to_string(p.count) + " particles cannot fit in the fill volume (" +
                                            "solid fraction " + format_number(v_p / v_box) +
                                            " > 0.64); at most " + std::to_string(n_max) + " fit");
  }
}
}  // namespace

double nominal_mass_kg(const ParticleSpec& p) { return p.density_kg_per_m3 * std::numbers::pi * std::pow(p.diameter_m, 3) / 6.0; }

double collision_time_s(const ParticleSpec& p) {
  // Undamped linear spring, nominal pair: m_ij = m/2, omega = sqrt(kn / m_ij), t_c = pi / omega.
  double m_ij = 0.5 * nominal_mass_kg(p);
  double dmin = p.sizes.kind == "mono" ? 1.0 : p.sizes.min_factor;  // smallest particles collide fastest
  m_ij *= dmin * dmin * dmin;
  return std::numbers::pi / std::sqrt(p.material.kn_N_per_m / m_ij);
}

double stable_dt_limit_s(const ParticleSpec& p) { return collision_time_s(p) / 5.0; }

const char* gas_model_name(GasModel m) { return names_of(m).name; }

const char* gas_method_name(GasModel m) { return names_of(m).method; }

Scene parse_scene(const Json& j) {
  Scene s;
  s.source = j;
  Fields root(j, "");
  root.doc("scene format version");
  s.version = static_cast<int>(root.integer("version", 1, 1000));
  if (s.version != kSceneVersion)
    root.fail("version", "= " + std::to_string(s.version) + " is a scene of another version; this bedlab reads version " +
                             std::to_string(kSceneVersion));
  root.doc("short name, used in titles and output names");
  s.name = root.text("name", std::string("unnamed"));
  root.doc("two or three sentences: what the scene is and what it shows");
  s.description = root.text("description", std::string());
  root.doc("set by the loader to the scene file's folder (relative paths resolve against it); not written by hand");
  std::string scene_dir = root.text("scene_dir", std::string());  // set by load_scene_file

  root.doc("the simulation box, origin at 0");
  Fields dom = root.object("domain", true);
  dom.doc("box size L_x, L_y (height, against gravity), L_z, m");
  s.box_m = dom.vec3("size_m", 1e-5, 100);
  dom.finish();

  root.doc("kind of each box face");
  Fields walls = root.object("walls");
  for (int k = 0; k < 6; ++k) {
    walls.doc("wall: particles bounce, the gas sees a wall; open: particles leave (y_min / y_max are always the gas "
              "inlet / outlet); periodic: paired with the opposite face (fixed particles only)");
    s.walls.face[k] = walls.choice(Walls::kNames[k], {"wall", "open", "periodic"}, std::string("wall"));
  }
  for (int a = 0; a < 3; ++a)
    if ((s.walls.face[2 * a] == "periodic") != (s.walls.face[2 * a + 1] == "periodic"))
      walls.fail(Walls::kNames[2 * a + 1], std::string("must be \"periodic\" too when ") + Walls::kNames[2 * a] +
                                               " is (periodic faces come in pairs)");
  walls.finish();

  root.doc("gravitational acceleration, m/s^2");
  s.gravity_m_per_s2 = root.vec3("gravity_m_per_s2", -1000, 1000, Vec3{0, -9.81, 0});
  root.doc("the particles");
  s.particles = parse_particles(root.object("particles", true));
  root.doc("initial particle positions");
  s.packing = parse_packing(root.object("packing"), scene_dir);

  root.doc("which physics to build (scene explain says why each effect is built or not)");
  Fields fx = root.object("effects");
  fx.doc("body force m g");
  s.effects.gravity = fx.boolean("gravity", true);
  fx.doc("particle-particle contacts");
  s.effects.contacts = fx.boolean("contacts", true);
  fx.doc("tangential contact force (also needs material.friction > 0 and kt_N_per_m > 0)");
  s.effects.friction = fx.boolean("friction", true);
  fx.doc("contact torques and angular velocity");
  s.effects.rotation = fx.boolean("rotation", true);
  fx.doc("particle-wall contacts on faces of kind wall");
  s.effects.walls = fx.boolean("walls", true);
  fx.doc("false freezes every particle (a fixed bed; forces are still computed)");
  s.effects.dem = fx.boolean("dem", true);
  fx.finish();

  for (int k = 0; k < 6; ++k)
    if (s.walls.face[k] == "periodic" && s.effects.dem)
      throw InputError(std::string("walls.") + Walls::kNames[k],
                       "= \"periodic\" needs effects.dem = false: the DEM has no periodic images (use it for fixed "
                       "arrays such as the periodic drag scene)");

  root.doc("the gas and its model");
  Fields gas = root.object("gas");
  {
    gas.doc("none: DEM only; cfd: CFD-DEM (volume-averaged gas); lbm: LBM-DEM (lattice Boltzmann)");
    std::vector<std::string> allowed;
    for (const GasModelNames& g : kGasModels) allowed.emplace_back(g.name);
    const std::string m = gas.choice("model", allowed, std::string(gas_model_name(GasModel::None)));
    for (const GasModelNames& g : kGasModels)
      if (m == g.name) s.gas.model = g.model;
  }
  gas.doc("gas density, kg/m^3");
  s.gas.density_kg_per_m3 = gas.number("density_kg_per_m3", 0, 1e4, 1.14, true);
  gas.doc("gas dynamic viscosity, Pa s");
  s.gas.viscosity_Pa_s = gas.number("viscosity_Pa_s", 0, 10, 1.8e-5, true);
  gas.doc("CFD-DEM drag closure: Beetstra et al. (2007), Gidaspow (1994) or Di Felice (1994)");
  s.gas.drag = gas.choice("drag", {"beetstra", "gidaspow", "difelice"}, std::string("beetstra"));
  {
    gas.doc("superficial gas velocity U(t) at the inlet face y_min");
    Fields inlet = gas.object("inlet");
    s.gas.inlet = parse_inlet_schedule(inlet);
  }
  gas.doc("CFD-DEM settings (section gas.cfd)");
  if (const Json* c = gas.raw("cfd")) s.gas.cfd = *c;
  gas.doc("LBM-DEM settings (section gas.lbm)");
  if (const Json* l = gas.raw("lbm")) s.gas.lbm = *l;
  if (!s.gas.cfd.is_object()) gas.fail("cfd", "must be a JSON object");
  if (!s.gas.lbm.is_object()) gas.fail("lbm", "must be a JSON object");
  gas.finish();
  // With a gas model the bottom face is always the gas inlet and the top face the gas outlet
  // (unless periodic); the wall kind there says what the particles do: "wall" = a distributor
  // plate / mesh the particles rest on, "open" = particles leave the box.

  root.doc("time stepping");
  Fields run = root.object("run", true);
  run.doc("simulated time, s");
  s.run.duration_s = run.number("duration_s", 0, 1e6, std::nullopt, true);
  run.doc("DEM time step, s (0: dt_fraction_of_collision_time x the collision time); at most collision time / 5");
  s.run.dt_s = run.number("dt_s", 0, 1, 0.0);
  s.run.dt_fraction_given = run.has("dt_fraction_of_collision_time");
  run.doc("time step as a fraction of the smallest pair's collision time; with the default also capped for strong "
          "damping");
  s.run.dt_fraction_of_collision_time = run.number("dt_fraction_of_collision_time", 0, 0.2, 0.05, true);
  run.doc("Verlet list skin, m (0: 0.15 d)");
  s.run.neighbour_skin_m = run.number("neighbour_skin_m", 0, 1, 0.0);
  run.doc("OpenMP threads (0: all cores)");
  s.run.threads = static_cast<int>(run.integer("threads", 0, 1024, 0));
  double limit = stable_dt_limit_s(s.particles);
  if (s.run.dt_s > limit)
    run.fail("dt_s", "= " + format_number(s.run.dt_s) + " s is above the stable limit " + format_number(limit) +
                         " s (collision time / 5 for kn and the smallest particle); allowed (0, " +
                         format_number(limit) + "]");
  run.finish();

  root.doc("what the run writes");
  Fields out = root.object("output");
  out.doc("HDF5 snapshot interval, s (0: the first and last frame only)");
  s.output.snapshot_every_s = out.number("snapshot_every_s", 0, 1e6, 0.0);
  out.doc("headless PNG interval, s (0: none unless --png-every)");
  s.output.png_every_s = out.number("png_every_s", 0, 1e6, 0.0);
  out.doc("checkpoint interval for resume, s (0: the snapshot interval, else duration / 10)");
  s.output.checkpoint_every_s = out.number("checkpoint_every_s", 0, 1e6, 0.0);
  out.doc("wall seconds between progress lines");
  s.output.progress_every_s = out.number("progress_every_s", 0, 1e6, 1.0);
  out.doc("write HDF5 snapshots with an XDMF index");
  s.output.hdf5 = out.boolean("hdf5", true);
  out.doc("time averages in summary.json (pressure drop, ...) start here, s (below run.duration_s)");
  s.output.average_from_s = out.number("average_from_s", 0, 1e6, 0.0);
  if (s.output.average_from_s >= s.run.duration_s && s.output.average_from_s > 0)
    out.fail("average_from_s", "= " + format_number(s.output.average_from_s) + " must be below run.duration_s = " +
                                   format_number(s.run.duration_s));
  out.finish();

  root.doc("what the GUI shows for this scene");
  Fields gui = root.object("gui");
  gui.doc("compact recordings (bedlab-cli export, relative to the scene file) the GUI replays instead of running "
          "the scene live: one to replay, two side by side; for scenes too slow to show their effect live. "
          "bedlab-cli run ignores it; --set gui.recording=[] runs the scene live in the GUI");
  s.gui.recording = gui.strings("recording", 0, 2);
  for (std::string& r : s.gui.recording) {
    std::filesystem::path p(r);
    if (p.is_relative() && !scene_dir.empty()) p = std::filesystem::path(scene_dir) / p;
    r = p.string();
  }
  gui.doc("one line the GUI shows over the recording (what it is, and how fast the scene runs live)");
  s.gui.recording_note = gui.text("recording_note", std::string());
  gui.finish();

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
