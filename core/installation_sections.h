// Internal to core: the readers of the installation file's sections, used by
// core/installation.cpp's Read (in dependency order: carrier, rings, runs).
// Each reader checks its own keys through the TableReader and fails with the
// file, key and expected value.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/installation.h"
#include "core/installation_toml_reader.h"
#include "core/parameter_checks.h"

namespace simchair::installation_toml {

// Fails on the first problem of a value read from the reader's table
// (core/parameter_checks.h), but those of the keys under `not_yet_read`.
void FailOnProblems(const TableReader& reader, const std::vector<ParameterProblem>& problems,
                    const std::string& not_yet_read = "");

// The carrier and its path (installation_sections.cpp).
void CheckAngle(TableReader& reader, const std::string& key, double value_deg, double lo, double hi);
GripSectionParameters ReadGripSection(TableReader& t, Eigen::Vector3d* centre);
void ReadInstallationName(TableReader r, Installation* inst);
void ReadRope(TableReader r, const std::string& file_name, Installation* inst);
void ReadBullWheel(TableReader r, Installation* inst);
void ReadLiner(TableReader r, const std::filesystem::path& base, Installation* inst);
void ReadGrip(TableReader r, const std::string& file_name, Installation* inst);
void ReadHangerChair(TableReader r, Installation* inst);
void ReadSeats(TableReader r, Installation* inst);

// The rubbers and the rings (installation_ring_sections.cpp).
RubberMaterial ReadRubber(TableReader reader, const std::string& name);
RubberModelControls ReadModelControls(std::optional<TableReader> reader, double thickness_m);
void RefuseContactAngle(TableReader& reader, const std::string& placed_by);
void ReadRubbers(TableReader r, const toml::table& root, Installation* inst);
RubberMaterial RubberNamed(TableReader& r, const std::string& key, const Installation& inst);
void ReadHoldDownRing(TableReader r, const std::string& file_name, Installation* inst);
void ReadGuideRing(TableReader r, Installation* inst);

// The simulation, the load cases and the fatigue assessment
// (installation_case_sections.cpp).
void ReadSimulation(TableReader& top, Installation* inst);
void ReadLoadCases(TableReader& top, const std::string& file_name, Installation* inst);
FatigueParameters ReadFatigue(TableReader r, const Installation& inst);
// [sensitivity] (installation_sensitivity_section.cpp): the entries' form
// (keys, levels, low <= high); whether each key is a number of the file and
// each level a valid value is the sensitivity study's check (it builds the
// variants), pipeline/design_sensitivity.h.
std::vector<SensitivityInput> ReadSensitivity(TableReader r);

}  // namespace simchair::installation_toml
