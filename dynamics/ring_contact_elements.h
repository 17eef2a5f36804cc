// The two rings as contact elements (contact_element.h), views of the
// carrier's force model (carrier_forces.h; docs/dynamics.md "Rings"):
// - the hold-down ring's insert pushes the hanger head H along its normal
//   with the insert's force-depth curve (hold_down_ring_contact.h);
// - the guide ring's cushion pushes the hanger arm's point P with (F_h, F_v)
//   of the effective table over offset and depth (guide_ring_contact.h,
//   cushion_force_table.h).
// A ring only pushes: zero when clear, from zero at first touch; with a
// rubber loss factor its force is Hunt-Crossley's F_el(d) max(0, 1 + c d')
// (ring_contact_damping.h), the cushion's (F_h, F_v) scaled alike.
#pragma once

#include "dynamics/contact_element.h"

namespace simchair {

class HoldDownRingElement final : public ContactElement {
 public:
  explicit HoldDownRingElement(const CarrierForceModel& forces) : f_(forces) {}
  const char* name() const override { return "hold_down"; }
  bool active() const override { return f_.hold_down.has_value(); }
  CarrierContactPoint point() const override { return CarrierContactPoint::kHangerHead; }
  double Depth_m(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c) const override;
  void AddLoads(const AccompanyingFrameState& frame, bool in_contact, const CarrierKinematics& k,
                AppliedLoads* loads) const override;
  void CheckCovers(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c,
                   double t) const override;
  void RefuseStartInside(double depth_m, double t) const override;
  void AddExcursions(int index, const PassageResult& result, double output_interval_s,
                     std::vector<TableExcursion>* off_table, std::vector<TableExcursion>* on_steel) const override;
  void AppendColumns(int index, std::vector<TimeseriesColumn>* columns) const override;

 private:
  const CarrierForceModel& f_;
};

class GuideRingElement final : public ContactElement {
 public:
  explicit GuideRingElement(const CarrierForceModel& forces) : f_(forces) {}
  const char* name() const override { return "guide_ring"; }
  bool active() const override { return f_.guide_ring.has_value(); }
  CarrierContactPoint point() const override { return CarrierContactPoint::kHangerArm; }
  double Depth_m(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c) const override;
  void AddLoads(const AccompanyingFrameState& frame, bool in_contact, const CarrierKinematics& k,
                AppliedLoads* loads) const override;
  void CheckCovers(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c,
                   double t) const override;
  void RefuseStartInside(double depth_m, double t) const override;
  void AddExcursions(int index, const PassageResult& result, double output_interval_s,
                     std::vector<TableExcursion>* off_table, std::vector<TableExcursion>* on_steel) const override;
  void AppendColumns(int index, std::vector<TimeseriesColumn>* columns) const override;

 private:
  const CarrierForceModel& f_;
};

}  // namespace simchair
