#pragma once
// What became of a finger of a grasp: its contact holds, it is at rest, or a filter dropped its
// contact. One enum for the planner, the writers and the readers; the names are the bytes of the
// lists and part files, so they never change.
#include <optional>
#include <string_view>

namespace graspgen {

enum class ContactStatus { Contact, Rest, FilteredForceEllipsoid, FilteredSharpEdge };

inline constexpr ContactStatus kContactStatuses[] = {ContactStatus::Contact, ContactStatus::Rest,
                                                     ContactStatus::FilteredForceEllipsoid, ContactStatus::FilteredSharpEdge};

// the written name: "contact", "rest", "filtered:force_ellipsoid", "filtered:sharp_edge"
constexpr const char* contactStatusName(ContactStatus s) {
  switch (s) {
    case ContactStatus::Contact: return "contact";
    case ContactStatus::Rest: return "rest";
    case ContactStatus::FilteredForceEllipsoid: return "filtered:force_ellipsoid";
    case ContactStatus::FilteredSharpEdge: return "filtered:sharp_edge";
  }
  return "?";
}

// the status of a written name; nullopt for any other text (the readers turn it into an Error)
inline std::optional<ContactStatus> parseContactStatus(std::string_view name) {
  for (ContactStatus s : kContactStatuses)
    if (name == contactStatusName(s)) return s;
  return std::nullopt;
}

}  // namespace graspgen
