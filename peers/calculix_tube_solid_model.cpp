// The CalculiX continuum models of calculix_tube_solid_model.h: the CHS
// cantilever (hex20 or B32R PIPE) and the guide ring on its feet as hex20
// tubes. The meshes are built by calculix_hex20_tube_mesh.h, the deck's cards
// written by calculix_solid_deck_cards.h; ccx is run and its .dat read by
// peers/calculix_beam_model.h.
#include "peers/calculix_tube_solid_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "meshes/guide_ring_mesh.h"
#include "peers/calculix_beam_model.h"
#include "peers/calculix_hex20_tube_mesh.h"
#include "peers/calculix_solid_deck_cards.h"

namespace simchair {

using calculix_solid::AddTube;
using calculix_solid::CheckMesh;
using calculix_solid::kPi;
using calculix_solid::Number;
using calculix_solid::SectionWeights;
using calculix_solid::SolidGeometry;
using calculix_solid::TubePart;
using calculix_solid::TubeStation;
using calculix_solid::WriteBeamClampEquations;
using calculix_solid::WriteElements;
using calculix_solid::WriteMaterial;
using calculix_solid::WriteMeanDisplacementEquations;
using calculix_solid::WriteNodes;
using calculix_solid::WriteNodeSet;

CalculixSolidDeck CalculixTubeCantileverInput(const CalculixTubeCantilever& c) {
  CheckMesh(c.mesh, "tube cantilever");
  if (!(c.length_m > 0.0)) throw InputError("tube cantilever: length " + Number(c.length_m) + " m, expected > 0");
  int along = std::max(1, static_cast<int>(std::ceil(c.length_m / c.mesh.max_element_length_m - 1e-9)));
  if (c.clamped_clamped) along += along % 2;  // a section at mid-length
  std::vector<TubeStation> stations;
  for (int k = 0; k <= 2 * along; ++k) {
    stations.push_back({Eigen::Vector3d(c.length_m * k / (2 * along), 0, 0), Eigen::Vector3d::UnitY(),
                        Eigen::Vector3d::UnitZ()});
  }
  SolidGeometry g;
  const TubePart tube = AddTube(g, stations, false, c.tube.outer_radius_m - c.tube.wall_m, c.tube.outer_radius_m,
                                c.mesh.elements_around, c.mesh.elements_through_wall);
  CalculixSolidDeck deck;
  deck.node_count = static_cast<int>(g.p_nodes_m.size());
  deck.element_count = static_cast<int>(g.elements.size());
  const size_t load_section = c.clamped_clamped ? static_cast<size_t>(along / 2) : static_cast<size_t>(along);
  const double x_load = c.clamped_clamped ? 0.5 * c.length_m : c.length_m;
  const int tip = g.AddNode(Eigen::Vector3d(x_load, 0, 0));
  const int tip_rotation = g.AddNode(Eigen::Vector3d(x_load, 0, 0));
  deck.reference_nodes = {tip};

  std::ostringstream out;
  out << "** simchair: CHS " << Number(2e3 * c.tube.outer_radius_m) << "x" << Number(1e3 * c.tube.wall_m)
      << (c.clamped_clamped ? " clamped-clamped" : " cantilever") << ", L = " << Number(c.length_m)
      << " m, hex20 continuum\n*NODE, NSET=NALL\n";
  WriteNodes(out, g.p_nodes_m, 1, tip_rotation);
  WriteElements(out, g, tube.elements, c.element, "EALL");
  WriteNodeSet(out, "NTIP", {tip});
  WriteMaterial(out, c.youngs_modulus_Pa, c.poisson_ratio);
  out << "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n";
  if (c.rigid_load_section) {
    WriteNodeSet(out, "LOADSECTION", tube.section_nodes[load_section]);
    out << "*RIGID BODY, NSET=LOADSECTION, REF NODE=" << tip << ", ROT NODE=" << tip_rotation << "\n";
  } else {
    WriteMeanDisplacementEquations(out, tip, SectionWeights(g, tube.section_faces[load_section]));
  }
  std::vector<size_t> supported = {0};
  if (c.clamped_clamped) supported.push_back(static_cast<size_t>(along));
  std::vector<int> clamped_nodes;
  for (size_t section : supported) {
    if (c.root == CantileverRoot::kSectionMeanClamp) {
      WriteBeamClampEquations(out, g, SectionWeights(g, tube.section_faces[section]));
    } else {
      clamped_nodes.insert(clamped_nodes.end(), tube.section_nodes[section].begin(), tube.section_nodes[section].end());
    }
  }
  if (!clamped_nodes.empty()) {
    WriteNodeSet(out, "ROOT", clamped_nodes);
    out << "*BOUNDARY\nROOT, 1, 3\n";
  }
  if (!c.rigid_load_section) out << "*BOUNDARY\n" << tip_rotation << ", 1, 3\n";  // unused node held
  out << "*STEP\n*STATIC\n*CLOAD\n" << tip << ", 2, 1.\n*NODE PRINT, NSET=NTIP\nU\n*END STEP\n";
  const std::string text = out.str();
  deck.input = text;
  return deck;
}

CalculixSolidDeck CalculixPipeBeamCantileverInput(const CalculixTubeCantilever& c, int elements) {
  if (elements < 1 || !(c.length_m > 0.0)) throw InputError("pipe beam cantilever: need >= 1 element and L > 0");
  if (c.clamped_clamped) elements += elements % 2;  // a node at mid-length
  std::ostringstream out;
  out << "** simchair: CHS " << (c.clamped_clamped ? "clamped-clamped beam" : "cantilever")
      << " as B32R PIPE beams\n*NODE, NSET=NALL\n";
  for (int n = 0; n <= 2 * elements; ++n) out << n + 1 << ", " << Number(c.length_m * n / (2 * elements)) << ", 0, 0\n";
  out << "*ELEMENT, TYPE=B32R, ELSET=EALL\n";
  for (int e = 0; e < elements; ++e) out << e + 1 << ", " << 2 * e + 1 << ", " << 2 * e + 2 << ", " << 2 * e + 3 << "\n";
  const int tip = c.clamped_clamped ? elements + 1 : 2 * elements + 1;
  out << "*NSET, NSET=NTIP\n" << tip << "\n";
  WriteMaterial(out, c.youngs_modulus_Pa, c.poisson_ratio);
  out << "*BEAM SECTION, ELSET=EALL, MATERIAL=STEEL, SECTION=PIPE\n"
      << Number(c.tube.outer_radius_m) << ", " << Number(c.tube.wall_m) << "\n0, 0, 1\n";
  out << "*BOUNDARY\n1, 1, 6\n";
  if (c.clamped_clamped) out << 2 * elements + 1 << ", 1, 6\n";
  out << "*STEP\n*STATIC\n*CLOAD\n" << tip << ", 2, 1.\n*NODE PRINT, NSET=NTIP\nU\n*END STEP\n";
  CalculixSolidDeck deck;
  deck.input = out.str();
  deck.node_count = 2 * elements + 1;
  deck.element_count = elements;
  deck.reference_nodes = {tip};
  return deck;
}

double CalculixCantileverTipDeflection(const CalculixSolidDeck& deck, const std::string& work_dir) {
  const std::vector<CalculixDisplacementBlock> blocks = ParseCalculixDisplacements(RunCalculix(deck.input, work_dir));
  const CalculixDisplacementBlock& b = blocks.front();
  for (size_t r = 0; r < b.nodes.size(); ++r) {
    if (b.nodes[r] == deck.reference_nodes.front()) return b.u_m[r].y();
  }
  throw SolverError("ccx .dat in " + work_dir + " has no displacement of the tip node");
}

namespace {

// The ring's angles: segment 0 is [0, 2 pi / feet]; the ring's element ends
// (its sections c = 0, 1, ...) fall on every foot and every load angle, the
// arcs between them evenly divided.
struct RingLayout {
  double segment_rad = 0.0;
  double merge_rad = 0.0;                // angles closer than this are one
  std::vector<double> element_ends_rad;  // [0, 2 pi)

  // The ring section at theta; a SolverError if none is there.
  int SectionAt(double theta) const {
    for (size_t k = 0; k < element_ends_rad.size(); ++k) {
      if (std::abs(element_ends_rad[k] - theta) <= merge_rad ||
          std::abs(element_ends_rad[k] + 2.0 * kPi - theta) <= merge_rad) {
        return static_cast<int>(k);
      }
    }
    throw SolverError("solid ring model: no ring section at " + Number(theta * 180 / kPi) + " deg");
  }
};

// Throws InputError for a load angle outside segment 0.
RingLayout MakeRingLayout(const GuideRingSteelParameters& steel, const std::vector<double>& load_theta_rad,
                          const TubeSolidMeshResolution& ring_mesh) {
  RingLayout layout;
  const double segment = 2.0 * kPi / steel.feet;
  const double merge = 1e-9 * segment;
  layout.segment_rad = segment;
  layout.merge_rad = merge;
  std::vector<double> required;
  for (int f = 0; f <= steel.feet; ++f) required.push_back(f * segment);
  for (double t : load_theta_rad) {
    if (!(t >= -merge && t <= segment + merge)) {
      throw InputError("solid ring model: load angle " + Number(t * 180 / kPi) + " deg outside segment 0 (0 .. " +
                       Number(segment * 180 / kPi) + " deg)");
    }
    required.push_back(std::clamp(t, 0.0, segment));
  }
  std::sort(required.begin(), required.end());
  for (size_t k = 0; k + 1 < required.size(); ++k) {
    const double a = required[k], b = required[k + 1];
    if (b - a <= merge) continue;
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) * steel.radius_m /
                                                                   ring_mesh.max_element_length_m - 1e-9)));
    for (int p = 0; p < pieces; ++p) layout.element_ends_rad.push_back(a + (b - a) * p / pieces);
  }
  return layout;
}

// The half-stations of the closed ring tube: each element end and the
// midside after it, on the ring's centre circle.
std::vector<TubeStation> RingStations(const GuideRingSteelParameters& steel, const RingLayout& layout) {
  const std::vector<double>& ends = layout.element_ends_rad;
  std::vector<TubeStation> ring_stations;
  const auto ring_station = [&](double theta) {
    return TubeStation{steel.radius_m * RingRadialUnit(theta), RingRadialUnit(theta), Eigen::Vector3d::UnitZ()};
  };
  for (size_t k = 0; k < ends.size(); ++k) {
    const double next = k + 1 < ends.size() ? ends[k + 1] : 2.0 * kPi;
    ring_stations.push_back(ring_station(ends[k]));
    ring_stations.push_back(ring_station(0.5 * (ends[k] + next)));
  }
  return ring_stations;
}

// The feet, straight and vertical from the ring's centre line at every foot
// angle up to their clamped ends.
std::vector<TubePart> AddFeet(SolidGeometry& g, const GuideRingSteelParameters& steel,
                              const CircularTubeDimensions& foot, const TubeSolidMeshResolution& foot_mesh,
                              double segment) {
  std::vector<TubePart> feet;
  const int foot_along =
      std::max(1, static_cast<int>(std::ceil(steel.foot_length_m / foot_mesh.max_element_length_m - 1e-9)));
  for (int f = 0; f < steel.feet; ++f) {
    const double theta = f * segment;
    std::vector<TubeStation> stations;
    for (int k = 0; k <= 2 * foot_along; ++k) {
      Eigen::Vector3d centre = steel.radius_m * RingRadialUnit(theta);
      centre.z() = steel.foot_length_m * k / (2 * foot_along);
      stations.push_back({centre, RingRadialUnit(theta), RingTangentialUnit(theta)});
    }
    feet.push_back(AddTube(g, stations, false, foot.outer_radius_m - foot.wall_m, foot.outer_radius_m,
                           foot_mesh.elements_around, foot_mesh.elements_through_wall));
  }
  return feet;
}

struct LoadSection {
  int reference_node;
  int rotation_node;  // used by rigid_load_sections only
  int section;        // ring section; -1 at a foot (load on the joint's reference node)
};

// The meshed ring and feet with their reference nodes, numbered in this
// order: ring, feet, per foot the joint's reference and rotation node, then
// the load sections' nodes.
struct RingSolid {
  SolidGeometry g;
  TubePart ring;
  std::vector<TubePart> feet;
  int element_node_count = 0;
  std::vector<int> joint_reference, joint_rotation;
  std::vector<LoadSection> load_sections;
};

RingSolid MeshRingSolid(const GuideRingSteelParameters& steel, const CircularTubeDimensions& ring,
                        const CircularTubeDimensions& foot, const std::vector<double>& load_theta_rad,
                        const CalculixSolidRingOptions& options, const RingLayout& layout) {
  const double segment = layout.segment_rad, merge = layout.merge_rad;
  RingSolid m;
  SolidGeometry& g = m.g;
  m.ring = AddTube(g, RingStations(steel, layout), true, ring.outer_radius_m - ring.wall_m, ring.outer_radius_m,
                   options.ring_mesh.elements_around, options.ring_mesh.elements_through_wall);
  m.feet = AddFeet(g, steel, foot, options.foot_mesh, segment);
  m.element_node_count = static_cast<int>(g.p_nodes_m.size());
  for (int f = 0; f < steel.feet; ++f) {
    m.joint_reference.push_back(g.AddNode(steel.radius_m * RingRadialUnit(f * segment)));
    m.joint_rotation.push_back(g.AddNode(steel.radius_m * RingRadialUnit(f * segment)));
  }
  for (double t : load_theta_rad) {
    const double theta = std::clamp(t, 0.0, segment);
    if (theta <= merge || theta >= segment - merge) {
      m.load_sections.push_back({m.joint_reference[theta <= merge ? 0 : 1 % steel.feet], -1, -1});
    } else {
      const int reference = g.AddNode(steel.radius_m * RingRadialUnit(theta));
      const int rotation = options.rigid_load_sections ? g.AddNode(steel.radius_m * RingRadialUnit(theta)) : -1;
      m.load_sections.push_back({reference, rotation, layout.SectionAt(theta)});
    }
  }
  return m;
}

// Each foot's lower end and the ring's section there as one rigid body on
// the joint's reference node.
void WriteRingJoints(std::ostringstream& out, const GuideRingSteelParameters& steel, const RingSolid& m,
                     const RingLayout& layout) {
  for (int f = 0; f < steel.feet; ++f) {
    std::vector<int> joint = m.ring.section_nodes[static_cast<size_t>(layout.SectionAt(f * layout.segment_rad))];
    const auto& foot_end = m.feet[static_cast<size_t>(f)].section_nodes.front();
    joint.insert(joint.end(), foot_end.begin(), foot_end.end());
    const std::string name = "JOINT" + std::to_string(f);
    WriteNodeSet(out, name, joint);
    out << "*RIGID BODY, NSET=" << name << ", REF NODE=" << m.joint_reference[static_cast<size_t>(f)]
        << ", ROT NODE=" << m.joint_rotation[static_cast<size_t>(f)] << "\n";
  }
}

// The load sections on the ring: rigid, or tied to their reference node by
// the mean displacement (the load spread as a uniform traction).
void WriteRingLoadSections(std::ostringstream& out, const RingSolid& m, bool rigid_load_sections) {
  const std::vector<LoadSection>& load_sections = m.load_sections;
  for (size_t p = 0; p < load_sections.size(); ++p) {
    if (load_sections[p].section < 0) continue;
    if (rigid_load_sections) {
      const std::string name = "LOADSECTION" + std::to_string(p);
      WriteNodeSet(out, name, m.ring.section_nodes[static_cast<size_t>(load_sections[p].section)]);
      out << "*RIGID BODY, NSET=" << name << ", REF NODE=" << load_sections[p].reference_node
          << ", ROT NODE=" << load_sections[p].rotation_node << "\n";
      continue;
    }
    WriteMeanDisplacementEquations(
        out, load_sections[p].reference_node,
        SectionWeights(m.g, m.ring.section_faces[static_cast<size_t>(load_sections[p].section)]));
  }
}

// Two *STEPs per load angle: 1 N radial (outward), then 1 N vertical (up).
void WriteRingLoadSteps(std::ostringstream& out, const RingSolid& m, const std::vector<double>& load_theta_rad,
                        double segment) {
  for (size_t p = 0; p < load_theta_rad.size(); ++p) {
    const double theta = std::clamp(load_theta_rad[p], 0.0, segment);
    const Eigen::Vector3d radial = RingRadialUnit(theta);
    for (const Eigen::Vector3d& force : {radial, Eigen::Vector3d(Eigen::Vector3d::UnitZ())}) {
      out << "*STEP\n*STATIC\n*CLOAD, OP=NEW\n";
      for (int d = 0; d < 3; ++d) {
        out << m.load_sections[p].reference_node << ", " << d + 1 << ", " << Number(force(d)) << "\n";
      }
      out << "*NODE PRINT, NSET=LOADREF\nU\n*END STEP\n";
    }
  }
}

}  // namespace

CalculixSolidDeck CalculixSolidGuideRingInput(const GuideRingSteelParameters& steel,
                                              const std::vector<double>& load_theta_rad,
                                              const CalculixSolidRingOptions& options) {
  CheckMesh(options.ring_mesh, "solid ring mesh (ring)");
  CheckMesh(options.foot_mesh, "solid ring mesh (feet)");
  if (steel.foot_support != GuideRingSteelParameters::FootSupport::kClamped) {
    throw InputError("[guide_ring.steel].foot_support: the CalculiX continuum model has clamped feet only");
  }
  if (!(steel.radius_m > 0) || steel.feet < 3 || !(steel.foot_length_m > 0)) {
    throw InputError("[guide_ring.steel]: the continuum model needs radius > 0 m, feet >= 3, foot_length > 0 m");
  }
  const CircularTubeDimensions ring = CircularTubeDimensionsOf(steel.ring_section, "[guide_ring.steel].ring_section");
  const CircularTubeDimensions foot = CircularTubeDimensionsOf(steel.foot_section, "[guide_ring.steel].foot_section");
  const double nu = steel.youngs_modulus_Pa / (2.0 * steel.shear_modulus_Pa) - 1.0;
  const RingLayout layout = MakeRingLayout(steel, load_theta_rad, options.ring_mesh);
  const RingSolid m = MeshRingSolid(steel, ring, foot, load_theta_rad, options, layout);

  CalculixSolidDeck deck;
  deck.node_count = m.element_node_count;
  deck.element_count = static_cast<int>(m.g.elements.size());
  for (const LoadSection& s : m.load_sections) deck.reference_nodes.push_back(s.reference_node);

  std::ostringstream out;
  out << "** simchair guide ring as hex20 tubes: ring " << steel.ring_section << " R = " << Number(steel.radius_m)
      << " m, " << steel.feet << " feet " << steel.foot_section << " L = " << Number(steel.foot_length_m)
      << " m, rigid joints on the ring's centre line, feet clamped at the upper end section\n*NODE, NSET=NALL\n";
  WriteNodes(out, m.g.p_nodes_m, 1, static_cast<int>(m.g.p_nodes_m.size()));
  WriteElements(out, m.g, m.ring.elements, options.element, "RING");
  std::vector<int> foot_elements;
  for (const TubePart& p : m.feet) foot_elements.insert(foot_elements.end(), p.elements.begin(), p.elements.end());
  WriteElements(out, m.g, foot_elements, options.element, "FEET");
  WriteNodeSet(out, "LOADREF", deck.reference_nodes);
  std::vector<int> clamped;
  for (const TubePart& p : m.feet) {
    clamped.insert(clamped.end(), p.section_nodes.back().begin(), p.section_nodes.back().end());
  }
  WriteNodeSet(out, "FOOTTOPS", clamped);
  WriteMaterial(out, steel.youngs_modulus_Pa, nu);
  out << "*SOLID SECTION, ELSET=RING, MATERIAL=STEEL\n*SOLID SECTION, ELSET=FEET, MATERIAL=STEEL\n";
  WriteRingJoints(out, steel, m, layout);
  WriteRingLoadSections(out, m, options.rigid_load_sections);
  out << "*BOUNDARY\nFOOTTOPS, 1, 3\n";
  WriteRingLoadSteps(out, m, load_theta_rad, layout.segment_rad);
  deck.input = out.str();
  return deck;
}

std::vector<Eigen::Matrix2d> CalculixSolidGuideRingK1(const GuideRingSteelParameters& steel,
                                                      const std::vector<double>& load_theta_rad,
                                                      const CalculixSolidRingOptions& options,
                                                      const std::string& work_dir) {
  const CalculixSolidDeck deck = CalculixSolidGuideRingInput(steel, load_theta_rad, options);
  const std::vector<CalculixDisplacementBlock> blocks = ParseCalculixDisplacements(RunCalculix(deck.input, work_dir));
  if (blocks.size() != 2 * load_theta_rad.size()) {
    throw SolverError("ccx .dat in " + work_dir + ": " + std::to_string(blocks.size()) + " displacement blocks, " +
                      std::to_string(2 * load_theta_rad.size()) + " expected");
  }
  std::vector<Eigen::Matrix2d> k1;
  for (size_t p = 0; p < load_theta_rad.size(); ++p) {
    k1.push_back(CalculixRingK1(blocks[2 * p], blocks[2 * p + 1], deck.reference_nodes[p], load_theta_rad[p],
                                "solid ring model in " + work_dir + ", load point " + std::to_string(p)));
  }
  return k1;
}

}  // namespace simchair
