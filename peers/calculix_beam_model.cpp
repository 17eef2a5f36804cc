#include "peers/calculix_beam_model.h"
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "peers/calculix_tube_solid_model.h"
#include "meshes/beam_section.h"

namespace simchair {
namespace {

void WriteSection(std::ostringstream& out, CalculixBeamElement element, const std::string& elset,
                  const BeamSection& s, const std::string& key, const Eigen::Vector3d& direction_1) {
  const CircularTubeDimensions pipe = CircularTubeDimensionsOf(s.designation, "[guide_ring.steel]." + key);
  if (element == CalculixBeamElement::kB32RPipe) {
    out << "*BEAM SECTION, ELSET=" << elset << ", MATERIAL=STEEL, SECTION=PIPE\n"
        << pipe.outer_radius_m << ", " << pipe.wall_m << "\n";
  } else {
    out << "*BEAM SECTION, ELSET=" << elset << ", MATERIAL=STEEL, SECTION=GENERAL\n"
        << s.area_m2 << ", " << s.Iy_m4 << ", 0., " << s.Iz_m4 << ", " << s.shear_area_z_m2 / s.area_m2 << "\n";
  }
  out << direction_1.x() << ", " << direction_1.y() << ", " << direction_1.z() << "\n";
}

}  // namespace

std::string CalculixGuideRingInput(const GuideRingBeamMesh& mesh, const GuideRingSteelParameters& steel,
                                   CalculixBeamElement element, const std::vector<CalculixUnitLoad>& loads) {
  const double nu = steel.youngs_modulus_Pa / (2.0 * steel.shear_modulus_Pa) - 1.0;
  const BeamSection ring = BeamSectionFromDesignation(steel.ring_section, nu, "[guide_ring.steel].ring_section");
  const BeamSection foot = BeamSectionFromDesignation(steel.foot_section, nu, "[guide_ring.steel].foot_section");
  std::ostringstream out;
  out.precision(12);  // ccx reads at most 20 characters per number
  out << "** simchair guide ring beam model (" << (element == CalculixBeamElement::kB32RPipe ? "B32R PIPE" : "U1 GENERAL")
      << "), ring frame R: z up, theta from foot 0 about z\n*NODE, NSET=NALL\n";
  const int n = mesh.node_count();
  const auto coordinate = [](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; };
  for (int i = 0; i < n; ++i) {
    out << i + 1 << ", " << coordinate(mesh.p_R_nodes(i, 0)) << ", " << coordinate(mesh.p_R_nodes(i, 1)) << ", "
        << coordinate(mesh.p_R_nodes(i, 2)) << "\n";
  }
  if (element == CalculixBeamElement::kB32RPipe) {  // midside nodes on the straight elements
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
      const Eigen::RowVector3d mid =
          0.5 * (mesh.p_R_nodes.row(mesh.elements[e].node_1) + mesh.p_R_nodes.row(mesh.elements[e].node_2));
      out << n + 1 + static_cast<int>(e) << ", " << coordinate(mid(0)) << ", " << coordinate(mid(1)) << ", "
          << coordinate(mid(2)) << "\n";
    }
  }
  const char* type = element == CalculixBeamElement::kB32RPipe ? "B32R" : "U1";
  for (const auto member : {GuideRingBeamMesh::Member::kRing, GuideRingBeamMesh::Member::kFoot}) {
    out << "*ELEMENT, TYPE=" << type << ", ELSET=" << (member == GuideRingBeamMesh::Member::kRing ? "RING" : "FEET") << "\n";
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
      const auto& el = mesh.elements[e];
      if (el.member != member) continue;
      out << e + 1 << ", " << el.node_1 + 1 << ", ";
      if (element == CalculixBeamElement::kB32RPipe) out << n + 1 + static_cast<int>(e) << ", ";
      out << el.node_2 + 1 << "\n";
    }
  }
  if (element == CalculixBeamElement::kU1General) {
    out << "*USER ELEMENT, TYPE=U1, NODES=2, INTEGRATION POINTS=2, MAXDOF=6\n";
  }
  out << "*NSET, NSET=LOADNODES\n";
  for (int node : mesh.load_nodes) out << node + 1 << "\n";
  out << "*MATERIAL, NAME=STEEL\n*ELASTIC\n" << steel.youngs_modulus_Pa << ", " << nu << "\n";
  // Direction 1 must be normal to the member: vertical for the horizontal
  // ring, horizontal for the vertical feet (any horizontal vector is).
  WriteSection(out, element, "RING", ring, "ring_section", Eigen::Vector3d::UnitZ());
  WriteSection(out, element, "FEET", foot, "foot_section", Eigen::Vector3d::UnitX());
  const int last_restrained =
      steel.foot_support == GuideRingSteelParameters::FootSupport::kClamped ? 6 : 3;
  out << "*BOUNDARY\n";
  for (int node : mesh.support_nodes) out << node + 1 << ", 1, " << last_restrained << "\n";
  for (const CalculixUnitLoad& load : loads) {
    const int node = mesh.load_nodes.at(static_cast<size_t>(load.load_point)) + 1;
    out << "*STEP\n*STATIC\n*CLOAD, OP=NEW\n";
    for (int d = 0; d < 3; ++d) {
      out << node << ", " << d + 1 << ", " << coordinate(load.direction_R(d)) << "\n";
    }
    out << "*NODE PRINT, NSET=LOADNODES\nU\n*END STEP\n";
  }
  return out.str();
}

std::vector<CalculixDisplacementBlock> ParseCalculixDisplacements(std::string_view dat_text) {
  std::vector<CalculixDisplacementBlock> blocks;
  std::istringstream in{std::string(dat_text)};
  std::string line;
  CalculixDisplacementBlock* current = nullptr;
  while (std::getline(in, line)) {
    if (line.find("displacements") != std::string::npos) {
      blocks.emplace_back();
      current = &blocks.back();
      continue;
    }
    if (current == nullptr) continue;
    std::istringstream fields(line);
    int node = 0;
    double x = 0, y = 0, z = 0;
    if (fields >> node >> x >> y >> z) {
      current->nodes.push_back(node);
      current->u_m.emplace_back(x, y, z);
    } else if (line.find_first_not_of(" \t\r") != std::string::npos) {
      current = nullptr;  // another kind of block
    }
  }
  if (blocks.empty()) throw SolverError("CalculiX .dat file has no displacement blocks");
  return blocks;
}

Eigen::Matrix2d CalculixRingK1(const CalculixDisplacementBlock& radial_load,
                               const CalculixDisplacementBlock& vertical_load, int node, double theta_rad,
                               const std::string& where) {
  const Eigen::Vector3d radial = RingRadialUnit(theta_rad);
  Eigen::Matrix2d compliance_m_per_N;
  const CalculixDisplacementBlock* blocks[2] = {&radial_load, &vertical_load};
  for (int c = 0; c < 2; ++c) {
    const CalculixDisplacementBlock& b = *blocks[c];
    const auto it = std::find(b.nodes.begin(), b.nodes.end(), node);
    if (it == b.nodes.end()) {
      throw SolverError(where + ": no displacement of node " + std::to_string(node) + " in the ccx .dat");
    }
    const Eigen::Vector3d& u = b.u_m[static_cast<size_t>(it - b.nodes.begin())];
    compliance_m_per_N(0, c) = radial.dot(u);
    compliance_m_per_N(1, c) = u.z();
  }
  return compliance_m_per_N.inverse();
}

std::string RunCalculix(const std::string& input, const std::string& work_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(work_dir);
  WriteFileAtomically(fs::path(work_dir) / "job.inp", input);
  const std::string command = "cd '" + work_dir + "' && ccx -i job > ccx.log 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream dat(fs::path(work_dir) / "job.dat");
  std::stringstream text;
  text << dat.rdbuf();
  if (status != 0 || !dat) {
    throw SolverError("ccx failed (status " + std::to_string(status) + "); see " + work_dir + "/ccx.log");
  }
  return text.str();
}

}  // namespace simchair
