// Internal to core: the readers of the installation file's sections
// (core/installation_sections.cpp), used by core/installation.cpp's Read.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/installation.h"
#include "core/installation_toml_reader.h"

namespace simchair::installation_toml {

RubberMaterial ReadRubber(TableReader reader, const std::string& name);
RubberModelControls ReadModelControls(std::optional<TableReader> reader, double thickness_m);
void RefuseContactAngle(TableReader& reader, const std::string& placed_by);
void CheckAngle(TableReader& reader, const std::string& key, double value_deg, double lo, double hi);
GripSectionParameters ReadGripSection(TableReader& t, Eigen::Vector3d* centre);
FatigueParameters ReadFatigue(TableReader r, const Installation& inst);
void ReadInstallationName(TableReader r, Installation* inst);
void ReadRope(TableReader r, const std::string& file_name, Installation* inst);
void ReadBullWheel(TableReader r, Installation* inst);
void ReadLiner(TableReader r, const std::filesystem::path& base, Installation* inst);
void ReadGrip(TableReader r, const std::string& file_name, Installation* inst);
void ReadHangerChair(TableReader r, Installation* inst);
void ReadSeats(TableReader r, Installation* inst);
void ReadRubbers(TableReader r, const toml::table& root, Installation* inst);
RubberMaterial RubberNamed(TableReader& r, const std::string& key, const Installation& inst);
void ReadHoldDownRing(TableReader r, const std::string& file_name, Installation* inst);
void ReadGuideRing(TableReader r, Installation* inst);
void ReadSimulation(TableReader& top, Installation* inst);
void ReadLoadCases(TableReader& top, const std::string& file_name, Installation* inst);

}  // namespace simchair::installation_toml
