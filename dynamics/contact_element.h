// A contact element: a body fixed to the wheel that pushes the carrier's
// body 2 at one of its contact points (carrier_kinematics.h CarrierContactPoint),
// after Drake's ForceElement and Simbody's Force::Custom. The passage
// (passage_integrator.h) iterates the carrier's list of them: their event
// functions decide the contacts frozen over a step, their forces enter q_e
// (paper Eq. 8), their tables bound where the result is a computed curve,
// and each writes its columns of the time series and its contact intervals.
// The hold-down ring and the guide ring (ring_contact_elements.h) are two
// instances; contact_elements.h lists the carrier's.
#pragma once

#include <vector>

#include "dynamics/carrier_forces.h"
#include "dynamics/carrier_kinematics.h"

namespace simchair {

struct PassageResult;
struct TableExcursion;
struct TimeseriesColumn;

class ContactElement {
 public:
  virtual ~ContactElement() = default;

  // The element's name in summary.json's ring_contacts ("hold_down", "guide_ring").
  virtual const char* name() const = 0;
  // Whether it acts at all (a ring without its table is off: no event, no force).
  virtual bool active() const = 0;
  // The point of body 2 it pushes.
  virtual CarrierContactPoint point() const = 0;

  // The event function: the signed depth (m) of the carrier's configuration
  // c into the element at the frame's instant, positive in contact.
  virtual double Depth_m(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c) const = 0;
  // Its force on body 2 at point() (in contact; the table's analytic
  // continuation inside a step) and its diagnostics (the depth in or out of
  // contact) into *loads. Active elements only.
  virtual void AddLoads(const AccompanyingFrameState& frame, bool in_contact, const CarrierKinematics& k,
                        AppliedLoads* loads) const = 0;

  // Its validity at one state in contact: InputError when the motion leaves
  // its table and the table's out_of_range policy is "error".
  virtual void CheckCovers(const AccompanyingFrameState& frame, const CarrierConfiguration<double>& c,
                           double t) const = 0;
  // At the entry, the carrier depth_m inside it (past the tolerance): the
  // InputError naming the element and what would clear it.
  virtual void RefuseStartInside(double depth_m, double t) const = 0;
  // Its validity over a passage (table_coverage.h): where its samples in
  // contact (contact bit `index`) left its table's computed range, into
  // *off_table, and where they reached its steel, into *on_steel.
  virtual void AddExcursions(int index, const PassageResult& result, double output_interval_s,
                             std::vector<TableExcursion>* off_table, std::vector<TableExcursion>* on_steel) const = 0;
  // What it writes: its columns of timeseries.csv (timeseries_table.h), its
  // contact read from contact bit `index`.
  virtual void AppendColumns(int index, std::vector<TimeseriesColumn>* columns) const = 0;
};

}  // namespace simchair
