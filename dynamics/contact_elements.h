// The carrier's contact elements (contact_element.h) in index order -- the
// bits of ContactState, the order of the time series' columns and of the
// table excursions: kHoldDownRingElement, kGuideRingElement. A view of the
// force model, which must outlive it; cheap to make (no allocation), so
// every evaluation may make its own. A new contact element is a class
// beside ring_contact_elements.h and one more entry here.
#pragma once

#include <array>

#include "dynamics/ring_contact_elements.h"

namespace simchair {

class ContactElements {
 public:
  explicit ContactElements(const CarrierForceModel& forces)
      : hold_down_(forces), guide_ring_(forces), elements_{&hold_down_, &guide_ring_} {}
  ContactElements(const ContactElements&) = delete;
  ContactElements& operator=(const ContactElements&) = delete;

  static constexpr int size() { return kCount; }
  const ContactElement& operator[](int i) const { return *elements_[static_cast<std::size_t>(i)]; }
  bool AnyActive() const {
    for (const ContactElement* e : elements_)
      if (e->active()) return true;
    return false;
  }

 private:
  static constexpr int kCount = 2;
  static_assert(kHoldDownRingElement == 0 && kGuideRingElement == 1 && kCount <= kMaxContactElements);
  HoldDownRingElement hold_down_;
  GuideRingElement guide_ring_;
  std::array<const ContactElement*, kCount> elements_;
};

}  // namespace simchair
