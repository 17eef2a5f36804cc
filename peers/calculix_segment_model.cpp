#include "peers/calculix_segment_model.h"
#include "peers/calculix_dat_forces.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "core/error.h"
#include "peers/calculix_beam_model.h"

namespace simchair {
namespace {

const SegmentHeadLoading& SphericalHead(const SegmentRubberProblem& p) {
  if (!p.head || p.head->head.shape != RigidHead::Shape::kCapsule || p.head->head.length_m != 0.0)
    throw InputError("CalculiX segment model: the head must be a sphere (head_length = 0)");
  return *p.head;
}

// Smallest corner-to-corner edge of the contact faces: the contact element size.
double SmallestContactEdge_m(const SegmentRubberProblem& p) {
  double h = 1e300;
  for (int i : p.head->contact_faces) {
    const SegmentFace& f = p.mesh.faces[static_cast<size_t>(i)];
    for (int k = 0; k < 4; ++k)
      h = std::min(h, (p.mesh.nodes_m[static_cast<size_t>(f.nodes[k])] -
                       p.mesh.nodes_m[static_cast<size_t>(f.nodes[(k + 1) % 4])]).norm());
  }
  return h;
}

// C3D15 face (1-5) of a wedge with these corner nodes: 1 = 123, 2 = 456,
// 3 = 1254, 4 = 2365, 5 = 3146 (ccx's numbering, 1-based corners).
int WedgeFace(const std::array<int, 15>& w, const SegmentFace& f) {
  static const std::vector<std::vector<int>> kFaces = {{0, 1, 2}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  const int corners = f.node_count == 8 ? 4 : 3;
  const std::set<int> want(f.nodes.begin(), f.nodes.begin() + corners);
  for (size_t k = 0; k < kFaces.size(); ++k) {
    std::set<int> have;
    for (int c : kFaces[k]) have.insert(w[static_cast<size_t>(c)]);
    if (have == want) return static_cast<int>(k) + 1;
  }
  throw SolverError("CalculiX segment model: a contact face is no face of its wedge " + std::to_string(f.element));
}

void WriteRubber(const SegmentRubberProblem& p, std::ostringstream& out) {
  out << "*NODE, NSET=NRUBBER\n";
  for (size_t i = 0; i < p.mesh.nodes_m.size(); ++i) {
    const Eigen::Vector3d& x = p.mesh.nodes_m[i];
    out << i + 1 << ", " << x.x() << ", " << x.y() << ", " << x.z() << "\n";
  }
  out << "*ELEMENT, TYPE=C3D15, ELSET=RUBBER\n";
  for (size_t e = 0; e < p.mesh.wedges.size(); ++e) {
    out << e + 1;
    for (int k = 0; k < 15; ++k) out << ", " << p.mesh.wedges[e][static_cast<size_t>(k)] + 1;
    out << "\n";
  }
  out << "*SURFACE, NAME=RUBBER_FREE, TYPE=ELEMENT\n";
  for (int i : p.head->contact_faces) {
    const SegmentFace& f = p.mesh.faces[static_cast<size_t>(i)];
    out << f.element + 1 << ", S" << WedgeFace(p.mesh.wedges[static_cast<size_t>(f.element)], f) << "\n";
  }
  const HyperelasticMaterial& mat = p.material;
  const double D1 = 2.0 / mat.bulk_modulus_Pa;
  out << "*MATERIAL, NAME=RUBBER\n";
  if (mat.c01_Pa == 0.0)
    out << "*HYPERELASTIC, NEO HOOKE\n" << mat.c10_Pa << ", " << D1 << "\n";
  else
    out << "*HYPERELASTIC, MOONEY-RIVLIN\n" << mat.c10_Pa << ", " << mat.c01_Pa << ", " << D1 << "\n";
  out << "*SOLID SECTION, ELSET=RUBBER, MATERIAL=RUBBER\n";
}

// The angles (alpha about e2, beta about e1) of the cap that cover the
// rubber's contact faces as seen from the head's centre, clamped to the cap's
// half angle, with a margin of two bricks beyond the symmetry planes.
struct CapRange {
  double lo[2], hi[2];
};
CapRange CapAngles(const SegmentRubberProblem& p, const Eigen::Vector3d& a, const Eigen::Vector3d& e1,
                   const Eigen::Vector3d& e2, double A, double margin) {
  CapRange r{{A, A}, {-A, -A}};
  for (int i : p.head->contact_faces)
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d d = p.mesh.nodes_m[static_cast<size_t>(p.mesh.faces[static_cast<size_t>(i)].nodes[k])] -
                                p.head->start_centre_m;
      const double angle[2] = {std::atan2(d.dot(e1), d.dot(a)), std::atan2(d.dot(e2), d.dot(a))};
      for (int c = 0; c < 2; ++c) {
        r.lo[c] = std::min(r.lo[c], angle[c]);
        r.hi[c] = std::max(r.hi[c], angle[c]);
      }
    }
  for (int c = 0; c < 2; ++c) {
    r.lo[c] = std::max(-A, r.lo[c] - margin);
    r.hi[c] = std::min(A, r.hi[c] + margin);
  }
  return r;
}

// The cap: node (i, j) of a grid in the directions
// normalize(a + tan(alpha_i) e1 + tan(beta_j) e2), at radii R - w (inner),
// R - w/2 (the bricks' vertical mid-edges), R (the contact face), bricks of
// about the contact faces' smallest edge along the arc. Bricks ccw seen from
// outside (e1 x e2 = a), so that face 2 (nodes 5-8) is the outer face.
void WriteHead(const SegmentRubberProblem& p, const CalculixSegmentOptions& o, double h_c, int first_element,
               std::ostringstream& out) {
  const SegmentHeadLoading& h = *p.head;
  const double R = h.head.radius_m, w = 0.15 * R;
  const Eigen::Vector3d a = (h.end_centre_m - h.start_centre_m).normalized();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - a.x() * a;
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitY() - a.y() * a;
  e1.normalize();
  const Eigen::Vector3d e2 = a.cross(e1);
  const double A = o.cap_half_angle_deg * std::numbers::pi / 180.0;
  const CapRange range = CapAngles(p, a, e1, e2, A, 2.0 * h_c / R);
  int bricks[2];
  for (int c = 0; c < 2; ++c)
    bricks[c] = std::max(2, static_cast<int>(std::ceil((range.hi[c] - range.lo[c]) * R / h_c)));
  std::map<std::array<int, 3>, int> id;
  int next = static_cast<int>(p.mesh.nodes_m.size()) + 1;
  out << "*NODE, NSET=HEAD\n";
  for (int layer = 0; layer < 3; ++layer)
    for (int i = 0; i <= 2 * bricks[0]; ++i)
      for (int j = 0; j <= 2 * bricks[1]; ++j) {
        if (layer == 1 ? (i % 2 || j % 2) : (i % 2 && j % 2)) continue;
        const double al = range.lo[0] + (range.hi[0] - range.lo[0]) * i / (2.0 * bricks[0]);
        const double be = range.lo[1] + (range.hi[1] - range.lo[1]) * j / (2.0 * bricks[1]);
        const Eigen::Vector3d d = (a + std::tan(al) * e1 + std::tan(be) * e2).normalized();
        const Eigen::Vector3d x = h.start_centre_m + (R - w + 0.5 * w * layer) * d;
        id[{layer, i, j}] = next;
        out << next++ << ", " << x.x() << ", " << x.y() << ", " << x.z() << "\n";
      }
  out << "*ELEMENT, TYPE=C3D20R, ELSET=STEEL\n";
  int e = first_element;
  for (int i = 0; i < 2 * bricks[0]; i += 2)
    for (int j = 0; j < 2 * bricks[1]; j += 2) {
      auto n = [&](int layer, int di, int dj) { return id.at({layer, i + di, j + dj}); };
      // ccx reads 16 entries on a line: the element number and 15 nodes, then the last 5.
      const std::array<int, 20> nodes = {n(0, 0, 0), n(0, 2, 0), n(0, 2, 2), n(0, 0, 2), n(2, 0, 0), n(2, 2, 0),
                                         n(2, 2, 2), n(2, 0, 2), n(0, 1, 0), n(0, 2, 1), n(0, 1, 2), n(0, 0, 1),
                                         n(2, 1, 0), n(2, 2, 1), n(2, 1, 2), n(2, 0, 1), n(1, 0, 0), n(1, 2, 0),
                                         n(1, 2, 2), n(1, 0, 2)};
      out << e++;
      for (int k = 0; k < 20; ++k) out << (k == 15 ? ",\n" : ", ") << nodes[static_cast<size_t>(k)];
      out << "\n";
    }
  out << "*SURFACE, NAME=HEAD_FACE, TYPE=ELEMENT\n";
  for (int k = first_element; k < e; ++k) out << k << ", S2\n";
  out << "*MATERIAL, NAME=STEEL\n*ELASTIC\n2.1e11, 0.3\n*SOLID SECTION, ELSET=STEEL, MATERIAL=STEEL\n";
}

}  // namespace

std::string CalculixSegmentInput(const SegmentRubberProblem& p, const CalculixSegmentOptions& o) {
  const SegmentHeadLoading& h = SphericalHead(p);
  if (o.increments < 1 || o.substeps < 1)
    throw InputError("CalculiX segment model: increments = " + std::to_string(o.increments) + ", substeps = " +
                     std::to_string(o.substeps) + ": expected >= 1");
  if (!(o.cap_half_angle_deg > 0.0 && o.cap_half_angle_deg < 80.0))
    throw InputError("CalculiX segment model: cap half angle " + std::to_string(o.cap_half_angle_deg) +
                     " deg: expected in (0, 80)");
  const double h_c = SmallestContactEdge_m(p);
  std::ostringstream out;
  out.precision(12);
  out << "** simchair: the 3-D insert segment (peers/calculix_segment_model.h)\n";
  WriteRubber(p, out);
  WriteHead(p, o, h_c, static_cast<int>(p.mesh.wedges.size()) + 1, out);
  out << "*SURFACE INTERACTION, NAME=RUBBER_STEEL\n*SURFACE BEHAVIOR, PRESSURE-OVERCLOSURE=LINEAR\n"
      << h.contact.normal_penalty_Pa_per_m << "\n";
  if (o.friction && h.contact.friction > 0.0)
    out << "*FRICTION\n" << h.contact.friction << ", " << h.contact.tangential_penalty_Pa_per_m << "\n";
  out << "*CONTACT PAIR, INTERACTION=RUBBER_STEEL, TYPE=SURFACE TO SURFACE\nRUBBER_FREE, HEAD_FACE\n";
  out << "*BOUNDARY\n";
  for (const auto& [dof, value] : p.prescribed)
    out << dof / 3 + 1 << ", " << dof % 3 + 1 << ", " << dof % 3 + 1 << ", " << value << "\n";
  // As the planar peer: largest increment 1/(substeps n), up to 20 cutbacks
  // (I_A) and 50 iterations (I_C) per increment.
  const int n = o.increments;
  const double dt = 1.0 / (n * o.substeps);
  out << "*STEP, NLGEOM, INC=" << 1000 * n << "\n*CONTROLS, PARAMETERS=TIME INCREMENTATION\n4, 8, 9, 50, 10, 4, 0, 20\n"
      << "*STATIC\n" << 0.4 * dt << ", 1.0, " << 1e-5 * dt << ", " << dt << "\n";
  const Eigen::Vector3d du = h.end_centre_m - h.start_centre_m;
  out << "*BOUNDARY\nHEAD, 1, 1, " << du.x() << "\nHEAD, 2, 2, " << du.y() << "\nHEAD, 3, 3, " << du.z() << "\n";
  out << "*NODE PRINT, NSET=HEAD, TOTALS=ONLY, FREQUENCY=1\nRF\n*END STEP\n";
  return out.str();
}

CalculixSegmentCurve ParseCalculixSegment(std::string_view dat_text) {
  CalculixSegmentCurve curve;
  for (const CalculixTotalForce& f : ParseCalculixTotalForces(dat_text, "HEAD")) {
    curve.time.push_back(f.time);
    curve.force_N.push_back(-f.force_N);  // RF holds the head on its path: the rubber's force is -RF
  }
  return curve;
}

CalculixSegmentCurve RunCalculixSegment(const SegmentRubberProblem& p, const CalculixSegmentOptions& o,
                                        const std::string& work_dir) {
  std::string dat;
  try {
    dat = RunCalculix(CalculixSegmentInput(p, o), work_dir);
  } catch (const SolverError&) {
    std::ifstream partial(std::filesystem::path(work_dir) / "job.dat");
    std::stringstream text;
    text << partial.rdbuf();
    double reached = 0.0;
    try {
      reached = ParseCalculixSegment(text.str()).time.back();
    } catch (const SolverError&) {
    }
    throw SolverError("ccx did not converge beyond step time " + std::to_string(reached) +
                      " for the 3-D insert segment; see " + work_dir + "/ccx.log");
  }
  const CalculixSegmentCurve all = ParseCalculixSegment(dat);
  if (!(all.time.back() > 1.0 - 1e-9))
    throw SolverError("ccx stopped at step time " + std::to_string(all.time.back()) + " for the 3-D insert segment");
  CalculixSegmentCurve curve;
  curve.force_N = ResampledAtEqualSteps(all.time, all.force_N, o.increments);
  for (int i = 1; i <= o.increments; ++i) curve.time.push_back(static_cast<double>(i) / o.increments);
  return curve;
}

}  // namespace simchair
