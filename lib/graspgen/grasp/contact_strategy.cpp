#include "graspgen/grasp/contact_strategy.hpp"

#include "graspgen/grasp/strategies/fingertip_contacts.hpp"
#include "graspgen/grasp/strategies/link_contacts.hpp"
#include "graspgen/grasp/strategies/pad_contacts.hpp"

namespace graspgen {

std::shared_ptr<const ContactStrategy> makeContactStrategy(ContactKind kind) {
  switch (kind) {
    case ContactKind::Links: return std::make_shared<const LinkContacts>();
    case ContactKind::Pads: return std::make_shared<const PadContacts>();
    case ContactKind::Fingertips: break;
  }
  return std::make_shared<const FingertipContacts>();
}

}  // namespace graspgen
