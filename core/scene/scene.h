// The scene: everything a run needs, in SI units, already validated.
//
// Parsed from JSON by parse_scene(); every field is checked against its allowed range and
// unknown keys are rejected (see fields.h). Gas-model sections ("gas.cfd", "gas.lbm") are kept
// as raw JSON here and parsed by their own modules when the engine builds those effects.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/vec3.h"
#include "scene/fields.h"
#include "scene/inlet_schedule.h"

namespace bedlab {

constexpr int kSceneVersion = 1;

struct Material {
  double kn_N_per_m = 1000;    // normal stiffness
  double kt_N_per_m = 500;     // tangential stiffness
  double restitution = 0.9;    // coefficient of restitution obtained in a binary collision, (0, 1]
  double friction = 0.1;       // Coulomb coefficient
  // How eta_n follows from the restitution: "exact" (the restitution obtained with the
  // max(0, ...) cut-off equals the input) or "textbook" (eta = -ln e / sqrt(pi^2 + ln^2 e),
  // as LAMMPS/LIGGGHTS use).
  std::string normal_damping = "exact";
  // eta_t of the tangential dashpot; negative means "same as eta_n".
  double tangential_damping = -1;
  // Mass used in the damping term: "pair" (m_ij of the two particles) or "nominal"
  // (the nominal sphere, as the peers' fixed gamma_n).
  std::string damping_mass = "pair";
};

struct SizeDistribution {
  std::string kind = "paper";  // "mono", "paper" (P(d) ~ 1/d^3), "uniform"
  double min_factor = 0.95, max_factor = 1.05;  // bounds as fractions of the nominal diameter
};

struct ParticleSpec {
  long long count = 0;
  double diameter_m = 0.9e-3;
  double density_kg_per_m3 = 1000;
  SizeDistribution sizes;
  Material material;
};

struct Packing {
  std::string kind = "random_fill";  // "random_fill", "lattice", "hdf5"
  std::uint64_t seed = 1;
  double fill_height_m = 0;          // random_fill: particles placed below this height (0 = whole box)
  Vec3 lattice_spacing_m;            // lattice: site spacing (0 = derived from the diameter)
  double initial_speed_m_per_s = 0;  // random velocity components in [-v, v]
  std::string file;                  // hdf5: a bedlab output file whose last snapshot seeds the run
};

// Walls per face: "wall" (particles bounce, gas sees a wall), "open" (particles leave freely
// / gas inlet or outlet) or "periodic" (in pairs: x_min with x_max...).
// Order: x_min, x_max, y_min, y_max, z_min, z_max. With a gas model y_min is always the gas
// inlet and y_max the outlet (unless periodic): "wall" there is a distributor / mesh for particles.
struct Walls {
  std::array<std::string, 6> face{"wall", "wall", "wall", "wall", "wall", "wall"};
  static constexpr std::array<const char*, 6> kNames{"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
};

// What the scene asks to simulate. The engine builds only these (and says why, see `scene explain`).
struct EffectSwitches {
  bool gravity = true;
  bool contacts = true;
  bool friction = true;   // built only if also material.friction > 0
  bool rotation = true;
  bool walls = true;      // particle-wall contacts on faces of kind "wall"
  bool dem = true;        // false freezes every particle (fixed packed bed)
};

// The gas model, parsed once from gas.model ("none", "cfd", "lbm").
enum class GasModel { None, Cfd, Lbm };
const char* gas_model_name(GasModel m);    // "none", "cfd", "lbm" (the scene-file spelling)
const char* gas_method_name(GasModel m);   // "dem", "cfd-dem", "lbm-dem" (Frame::method)

struct Gas {
  GasModel model = GasModel::None;
  double density_kg_per_m3 = 1.14;
  double viscosity_Pa_s = 1.8e-5;
  InletSchedule inlet;
  std::string drag = "beetstra";  // CFD-DEM closure
  Json cfd = Json::object();       // parsed by the CFD module
  Json lbm = Json::object();       // parsed by the LBM module
};

struct RunSettings {
  double duration_s = 0.1;
  double dt_s = 0;                          // 0: dt = collision time * dt_fraction
  double dt_fraction_of_collision_time = 0.05;
  bool dt_fraction_given = false;           // false: default fraction, capped for strong damping
  double neighbour_skin_m = 0;              // 0: 0.15 * nominal diameter
  int threads = 0;                          // 0: all cores (OpenMP default)
};

struct Outputs {
  double snapshot_every_s = 0;  // HDF5 snapshots (0: first and last only)
  double png_every_s = 0;       // headless PNGs (0: none unless --png-every)
  double checkpoint_every_s = 0; // atomic checkpoint for `resume` (0: snapshot interval, else duration / 10)
  double progress_every_s = 1;  // wall seconds between progress lines
  bool hdf5 = true;
  double average_from_s = 0;    // time averages (pressure drop) start here
};

// What the GUI does with the scene instead of running it live (bedlab-cli ignores it).
struct GuiSettings {
  // 1 compact recording (bedlab-cli export) to replay, or 2 to compare side by side; paths
  // resolved against the scene file's folder. Empty: the GUI runs the scene live.
  std::vector<std::string> recording;
  std::string recording_note;  // one line shown over the replay
};

struct Scene {
  int version = kSceneVersion;
  std::string name;
  std::string description;
  Vec3 box_m;
  Walls walls;
  Vec3 gravity_m_per_s2{0, -9.81, 0};
  ParticleSpec particles;
  Packing packing;
  EffectSwitches effects;
  Gas gas;
  RunSettings run;
  Outputs output;
  GuiSettings gui;
  Json source;  // the resolved JSON (after --set overrides), echoed into summary.json
};

// Parse and validate. Throws InputError naming the field and its allowed range.
Scene parse_scene(const Json& j);
Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});
// Apply "a.b.c=value" (value parsed as JSON if it parses, else as a string). Throws InputError.
void apply_override(Json& j, const std::string& assignment);

// Derived physics used by validation and the DEM (the time step a run takes, with its damping
// cap, is dem/time_step.h time_step_s).
double nominal_mass_kg(const ParticleSpec& p);
double collision_time_s(const ParticleSpec& p);  // pi / omega for the nominal pair, undamped
double stable_dt_limit_s(const ParticleSpec& p); // above this dt is refused (collision time / 5)

}  // namespace bedlab
