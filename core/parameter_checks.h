// The checks of the parameter types (core/installation_parameters.h), once
// per type: what values a model of the layers above accepts, with the key
// names of the installation file (docs/installation-schema.md). The TOML
// reader calls them after filling a value and reports a problem with the
// file and the table's path; any other front end (issue 31's Python setters)
// calls Validate; the stages take the values as valid and do not check again.
//
// Checked here: the values in SI as the types hold them. The reader keeps
// what only the file has (types, unknown keys, angles in the file's degrees
// against the wheel's wrap) and the checks that need another layer (the
// guide ring's tube from its section name, meshes/beam_section.h).
#pragma once

#include <string>
#include <vector>

#include "core/installation_parameters.h"

namespace simchair {

// One value a model does not accept: its key relative to the type's table
// ("insert_thickness", "model.max_depth_fraction") and what is wrong
// ("got 0, expected a positive number").
struct ParameterProblem {
  std::string key;
  std::string message;
};

// Every problem of the value, in key order of the file's table; empty: valid.
std::vector<ParameterProblem> Problems(const RubberMaterial& rubber);
std::vector<ParameterProblem> Problems(const RubberModelControls& controls);
// The ring's own keys and its model controls (its rubber is checked as its
// [rubbers.*] table).
std::vector<ParameterProblem> Problems(const HoldDownRingParameters& ring);
std::vector<ParameterProblem> Problems(const GuideRingSteelParameters& steel);
// With its steel ("steel.*") and cushion ("cushion.*") tables.
std::vector<ParameterProblem> Problems(const GuideRingParameters& ring);
// The carrier and its path (core/parameter_checks_carrier.cpp). The wheel's
// wrap angle is checked by the reader, in the file's degrees; its entry keys
// ("entry.ramp_length") against the arc it gives are checked here.
std::vector<ParameterProblem> Problems(const RopeParameters& rope);
std::vector<ParameterProblem> Problems(const BullWheelParameters& wheel);
// The torsion and swing constants; the pull-test paths are the reader's (files).
std::vector<ParameterProblem> Problems(const LinerParameters& liner);
// A described section's properties (0 for one not given) and notch factors.
std::vector<ParameterProblem> Problems(const GripSectionParameters& section);
// With its section ("section_aa.*") when described.
std::vector<ParameterProblem> Problems(const GripParameters& grip);
std::vector<ParameterProblem> Problems(const HangerChairParameters& hanger_chair);
std::vector<ParameterProblem> Problems(const SeatParameters& seats);
// The run sections (core/parameter_checks_cases.cpp); what needs the file's
// other tables (a load case's phi0_deg in degrees, its total mass against the
// bodies, seat indices, unique ids, the spectrum's load-case ids, fatigue's
// grip.section_aa) is the reader's.
std::vector<ParameterProblem> Problems(const SimulationControls& simulation);
// With its payload ("payload[j].mass").
std::vector<ParameterProblem> Problems(const LoadCase& load_case);
// Its S-N curve and spectrum ("spectrum[i].share"); none when not present.
std::vector<ParameterProblem> Problems(const FatigueParameters& fatigue);

template <typename T>
bool IsValid(const T& value) {
  return Problems(value).empty();
}

// Throws InputError "<table>.<key>: <message>" for the first problem of the
// value; `table` is where it sits in the file ("hold_down_ring", "rubbers.nbr").
template <typename T>
void Validate(const T& value, const std::string& table);

}  // namespace simchair
