#include "dynamics/ring_contact_elements.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "core/error.h"
#include "dynamics/ring_contact_damping.h"
#include "dynamics/table_excursion_tracker.h"
#include "dynamics/timeseries_table.h"

namespace simchair {

namespace {

std::string Millimetres(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", m * 1e3);
  return text;
}

// The one ring's message: where it is pressed and what would clear it.
[[noreturn]] void RefuseOverlap(const std::string& ring, const std::string& key, double overlap_m, double lead_in_rad,
                                double clearance_m, double t) {
  std::string message = "the carrier enters the wheel (t = " + std::to_string(t) + " s) " + Millimetres(overlap_m) +
                        " inside the " + ring + ": a contact that starts inside a ring would push with a step "
                        "force of the overlap; ";
  if (!(lead_in_rad > 0.0)) {
    message += "the ring has no lead-in (" + key + " = 0, in place from the entry instant). ";
  } else {
    message += "its lead-in starts it only " + Millimetres(clearance_m) + " clear. ";
  }
  if (overlap_m < clearance_m) {
    message += "A lead-in would clear it: " + key + " > 0 (e.g. 10 deg) starts the ring " + Millimetres(clearance_m) +
               " clear, more than the " + Millimetres(overlap_m) + " overlap, and eases it into place after the entry";
  } else {
    message += "No lead-in clears it (the ring starts at most " + Millimetres(clearance_m) +
               " clear): move the ring or start the carrier elsewhere";
  }
  throw InputError(message);
}

}  // namespace

// ---- the hold-down ring ----------------------------------------------------

double HoldDownRingElement::Depth_m(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c) const {
  return HoldDownInsertContact(f_.hold_down_insert, c.p_AH_0, frame).depth_m;
}

void HoldDownRingElement::AddLoads(const AccompanyingFrameState& frame, bool in_contact, const CarrierKinematics& k,
                                   AppliedLoads* loads) const {
  const HoldDownContact c = HoldDownInsertContact(f_.hold_down_insert, k.H.p_0, frame);
  loads->hold_down_depth_m = c.depth_m;
  if (!in_contact) return;
  loads->hold_down_force_N = f_.hold_down->Value(c.depth_m);
  if (f_.hold_down_damping_s_per_m != 0.0) {
    const double rate = HoldDownDepthRate_m_per_s(f_.hold_down_insert, c, k.H.v_0, frame);
    loads->hold_down_force_N = HuntCrossleyForce_N(loads->hold_down_force_N, f_.hold_down_damping_s_per_m, rate);
  }
  loads->F_H_0 = loads->hold_down_force_N * c.normal_0;
  const Eigen::Vector3d y0 = Eigen::Vector3d::UnitY();
  loads->hold_down_moment_Nm = k.H.p_0.cross(loads->F_H_0).dot(y0);
}

void HoldDownRingElement::CheckCovers(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c,
                                      double t) const {
  f_.hold_down->CheckCovers(Depth_m(frame, c), "depth_m", t);
}

void HoldDownRingElement::RefuseStartInside(double depth_m, double t) const {
  RefuseOverlap("hold-down ring's insert", "[hold_down_ring] lead_in_angle_deg", depth_m,
                f_.hold_down_insert.lead_in_rad, f_.hold_down_insert.clearance_m, t);
}

void HoldDownRingElement::AddExcursions(int index, const PassageResult& result, double output_interval_s,
                                        std::vector<TableExcursion>* off_table,
                                        std::vector<TableExcursion>* on_steel) const {
  // A table that continues on the steel past its rubber (issue 26) has the
  // steel's line past its last row as well: there it is on the steel, not off
  // its table.
  const bool continues_on_steel = std::isfinite(f_.hold_down_steel_from_depth_m);
  std::optional<coverage::ExcursionTracker> depth;
  if (!continues_on_steel) depth.emplace("hold_down_ring", "depth_m", f_.hold_down->x_min(), f_.hold_down->x_max());
  coverage::SteelTracker steel("hold_down_ring");
  coverage::ForEachSampleOnTheWheel(result, [&](const PassageSample& s, bool on_grid) {
    if (!s.contact[index]) return;
    if (depth) depth->Add(s.loads.hold_down_depth_m, s.t_s, on_grid);
    steel.Add(s.loads.hold_down_depth_m, f_.hold_down_steel_from_depth_m, s.t_s, on_grid);
  });
  if (depth) {
    if (std::optional<TableExcursion> e = depth->Result(output_interval_s)) {
      // The argument is the insert depth itself.
      e->depth_reached_m = e->reached;
      e->depth_computed_m = e->x_max;
      off_table->push_back(*e);
    }
  }
  if (std::optional<TableExcursion> e = steel.Result(output_interval_s)) on_steel->push_back(*e);
}

void HoldDownRingElement::AppendColumns(int index, std::vector<TimeseriesColumn>* columns) const {
  columns->push_back({"hold_down_contact", [index](const PassageSample& s) { return s.contact[index] ? 1.0 : 0.0; },
                      false});
  columns->push_back({"hold_down_M_Nm", [](const PassageSample& s) { return s.loads.hold_down_moment_Nm; }, true});
}

// ---- the guide ring --------------------------------------------------------

double GuideRingElement::Depth_m(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c) const {
  return GuideRingCushionContact(f_.guide_ring_cushion, c.p_AP_0, frame).depth_m;
}

void GuideRingElement::AddLoads(const AccompanyingFrameState& frame, bool in_contact, const CarrierKinematics& k,
                                AppliedLoads* loads) const {
  const GuideRingContact c = GuideRingCushionContact(f_.guide_ring_cushion, k.P.p_0, frame);
  loads->guide_ring_depth_m = c.depth_m;
  loads->guide_ring_offset_m = c.offset_m;
  if (!in_contact) return;
  CushionForceTable::Force F = f_.guide_ring->At(c.offset_m, c.depth_m);
  if (f_.guide_ring_damping_s_per_m != 0.0) {
    // The factor of F_h scales F_v too: the cushion's force keeps its direction.
    const double rate = GuideRingDepthRate_m_per_s(f_.guide_ring_cushion, c, k.P.v_0, frame);
    const double factor = HuntCrossleyForce_N(1.0, f_.guide_ring_damping_s_per_m, rate);
    F.F_h_N *= factor;
    F.F_v_N *= factor;
  }
  loads->guide_ring_F_h_N = F.F_h_N;
  loads->guide_ring_F_v_N = F.F_v_N;
  const Eigen::Vector3d z0 = Eigen::Vector3d::UnitZ();
  loads->F_P_0 = F.F_h_N * c.e_r_0 + F.F_v_N * z0;
}

void GuideRingElement::CheckCovers(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c,
                                   double t) const {
  const GuideRingContact g = GuideRingCushionContact(f_.guide_ring_cushion, c.p_AP_0, frame);
  f_.guide_ring->CheckCovers(g.offset_m, g.depth_m, t);
}

void GuideRingElement::RefuseStartInside(double depth_m, double t) const {
  RefuseOverlap("guide ring's cushion", "[guide_ring] lead_in_angle_deg", depth_m,
                f_.guide_ring_cushion.lead_in.lead_in_rad, f_.guide_ring_cushion.lead_in.clearance_m, t);
}

void GuideRingElement::AddExcursions(int index, const PassageResult& result, double output_interval_s,
                                     std::vector<TableExcursion>* off_table,
                                     std::vector<TableExcursion>* on_steel) const {
  const CushionForceTable& table = *f_.guide_ring;
  const bool continues_on_steel = std::isfinite(table.SteelFromDepth_m(0.0));
  std::optional<coverage::ExcursionTracker> depth, offset;
  if (!continues_on_steel) depth.emplace("guide_ring", "depth_m", table.depth_min(), table.depth_max());
  if (table.has_offsets()) offset.emplace("guide_ring_offset", "offset_m", table.offset_min(), table.offset_max());
  coverage::SteelTracker steel("guide_ring");
  coverage::ForEachSampleOnTheWheel(result, [&](const PassageSample& s, bool on_grid) {
    if (!s.contact[index]) return;
    if (depth) depth->Add(s.loads.guide_ring_depth_m, s.t_s, on_grid);
    if (offset) offset->Add(s.loads.guide_ring_offset_m, s.t_s, on_grid);
    steel.Add(s.loads.guide_ring_depth_m, table.SteelFromDepth_m(s.loads.guide_ring_offset_m), s.t_s, on_grid);
  });
  for (const std::optional<coverage::ExcursionTracker>* t : {&depth, &offset}) {
    if (!t->has_value()) continue;
    if (std::optional<TableExcursion> e = (*t)->Result(output_interval_s)) off_table->push_back(*e);
  }
  if (std::optional<TableExcursion> e = steel.Result(output_interval_s)) on_steel->push_back(*e);
}

void GuideRingElement::AppendColumns(int index, std::vector<TimeseriesColumn>* columns) const {
  columns->push_back({"guide_ring_contact", [index](const PassageSample& s) { return s.contact[index] ? 1.0 : 0.0; },
                      false});
  columns->push_back({"guide_ring_depth_m", [](const PassageSample& s) { return s.loads.guide_ring_depth_m; }, false});
  columns->push_back({"guide_ring_F_h_N", [](const PassageSample& s) { return s.loads.guide_ring_F_h_N; }, true});
  columns->push_back({"guide_ring_F_v_N", [](const PassageSample& s) { return s.loads.guide_ring_F_v_N; }, true});
}

}  // namespace simchair
