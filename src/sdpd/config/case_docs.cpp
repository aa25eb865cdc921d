// docs/case_file.md: the prose that is not about one key, around the key tables of every section
// (case_schema*.cpp) rendered by Section::document. The sdpd_case_file_docs tool writes it, and a unit
// test checks that the committed file is current.
#include "sdpd/config/case_reader.hpp"
#include "sdpd/config/case_schema.hpp"

namespace sdpd {
namespace {

constexpr const char* kHeader = R"(## Case-file reference

<!-- Generated from the key tables in src/sdpd/config/case_schema*.cpp and the prose of
src/sdpd/config/case_docs.cpp: edit those, then run `cmake --build build --target case_file_md`. -->

A case is a [TOML](https://toml.io) file; `examples/poiseuille_2d/case.toml` is a complete one. Every
key below may be left out, except `system.box`; its default is then used. `sdpd check CASE.toml`
prints the fully resolved case (every key with the value in use) and the numbers derived from it, and
`sdpd run` writes the same resolved case to `OUT/resolved.toml`, which can be run again as it is.

**Units.** sdpd has no built-in units: choose one consistent system (SI, or reduced units with
rho0 = L = eta = 1, ...) and give every value in it. Below, L is length, T time and M mass. In 2D a
"volume" is an area, so a density is M/L^2 and a dynamic viscosity M/T.

**Errors.** An unknown section or key, a value of the wrong type, a value out of range or a
contradiction between keys stops sdpd with exit code 2 and one message of the form

    case.toml:12: kernel.cutoff = 0.04: must be larger than lattice.spacing = 0.05 and at most 16 spacings (2-4 spacings are usual)

that is `file:line: key.path = value: what is allowed`. Where the key was not given (its default
caused the problem), the line is that of its section. Array elements are named `system.box[1]`.
Files larger than 1 MiB or with a line longer than 4096 characters are refused.

**Overrides.** `--set key.path=value` (repeatable, for `run` and `check`) replaces or adds one key
before the file is checked. The value is TOML (`--set time.steps=5`, `--set system.box=[1.0,0.5]`,
`--set "fluid.eos={type='ideal', sound_speed=5.0}"`); anything that is not valid TOML is taken as a
string (`--set kernel.type=lucy`). A number in the path indexes an array of tables
(`--set walls.1.velocity=[1.0,0.0]`). An error in an override names it:
`--set time.stepz=5: time.stepz = 5: unknown key; allowed in time: dt, lambda, safety, steps`.

Arrays marked "D numbers" have one entry per dimension: 2 in 2D, 3 in 3D. Axis names are
`"x"`, `"y"` and, in 3D, `"z"`.

**Models.** `[model] type` selects the fluid model: `"sdpd"` (the default) reads `[fluid]`
(with `[fluid.eos]`) and `[kernel]`; `"dpd"` reads `[dpd]` (with `[[dpd.pairs]]`) instead. A section or
key of the other model is an error (`case.toml:6: fluid.shear_viscosity = 1.0: only for model.type =
"sdpd" (this case has model.type = "dpd", whose fluid is set in [dpd]: ...)`), and so are the
SDPD-only keys elsewhere: with DPD, `lattice.spacing` (it follows from `dpd.density`), `time.dt =
"auto"`, `time.safety` and `walls[].beta_max`. `examples/` are SDPD cases; `bench/cases/dpd.toml` is a
complete DPD case.

)";

constexpr const char* kFooter = R"(### Checks across keys

Besides the range of each key, a case is refused when:

* `system.box[a]` is not a whole number of lattice steps along a (relative tolerance 1e-6), or
  shorter than one step, in a case with fluid particles or walls; the message gives the nearest valid
  lengths;
* a periodic `system.box[a]` is shorter than 2 `kernel.cutoff` (DPD: `dpd.cutoff`; a pair must meet
  only one periodic image of its partner);
* a periodic hexagonal lattice has an odd number of rows along y;
* `kernel.cutoff` is not larger than `lattice.spacing` (or exceeds 16 spacings);
* `fluid.bulk_viscosity` > (D+2) `fluid.shear_viscosity` / D;
* a wall lies along a periodic axis, moves along its normal, or shares its side with another wall;
* `[lees_edwards]` is given with a non-periodic x or y, with walls, with an offset per step above the
  cutoff, with only one of `strain_amplitude` and `angular_frequency`, or with neither `shear_rate`
  nor `strain_amplitude`;
* `initial.velocity = "taylor_green"` outside a 2D box periodic along x and y, or
  `"maxwell_boltzmann"` with `fluid.kT = 0` (DPD: `dpd.kT = 0`);
* the van der Waals fluid has b rho0 >= 1 or dP/drho <= 0 at rho0;
* the case would need more than 4e9 particles (fluid and walls; ids are 32-bit in the pair noise) or
  more than 80 % of the machine's memory at about 400 bytes per particle. This is checked before
  anything is allocated, so a huge box is a clear error, not a crash.

### Derived numbers (`sdpd check`)

After the resolved case, `check` prints: the number of fluid and wall particles, the lattice
neighbours inside the cutoff, the particle mass, the sound speed at rho0, the flow scales U, L and
nu, the thermal speed sqrt(kT/m), each dt limit and the chosen dt, the Reynolds number U L/nu, the
Mach number U/c, the thermal-to-flow speed ratio and the expected density variation
max(U^2, nu U/L, g L)/c^2 (Morris et al. 1997; keep it near 1 % or below for weak compressibility).
For DPD it prints Groot and Warren's estimates instead of the SPH dt limits: the pressure
rho kT + 0.101 a rho^2, the viscosity 45 m kT/(4 pi gamma r_c^3) + 2 pi gamma rho^2 r_c^5/1575, the
self-diffusion 45 kT/(2 pi gamma rho r_c^3) and Schmidt number, and the sound speed from that pressure
(c^2 = (kT + 2 0.101 a rho)/m); the flow scales use the estimated viscosity. They ignore (viscosity) or
fit (pressure) the conservative forces: docs/physics_notes.md has the measured values.
)";

}  // namespace

std::string caseFileMarkdown() {
  std::string out = kHeader;
  schema::caseSchema().document(out, "");
  return out + kFooter;
}

}  // namespace sdpd
