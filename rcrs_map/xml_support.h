#pragma once
/// @file Internal helpers of the GML and scenario readers: a parsed document that can name its elements.
/// Not for use outside agent/ (it exposes pugixml).

#include <pugixml.hpp>
#include <string>
#include <string_view>

#include "rcrs_map/map_error.h"

namespace rcrs::map::detail {

/// The local part of an XML name (`rcr:building` → `building`).
std::string_view local_name(const char* name);

/// True when the element's local name equals `name`.
bool is(const pugi::xml_node& node, std::string_view name);

/// An attribute by local name (`gml:id`, `rcr:floors` regardless of prefix), or an empty attribute.
pugi::xml_attribute attribute(const pugi::xml_node& node, std::string_view name);

/// A parsed XML document that remembers its text, to report lines.
class XmlDocument {
 public:
  /// Parses `text`; throws MapError (with the line) on malformed XML.
  XmlDocument(std::string text, std::string source);

  /// The root element.
  pugi::xml_node root() const { return doc_.document_element(); }
  /// The source name (file path).
  const std::string& source() const { return source_; }
  /// 1-based line of a node, 0 when unknown.
  int line_of(const pugi::xml_node& node) const;
  /// `prefix:name gml:id="…"` (or the first attribute) of an element, for messages.
  static std::string describe(const pugi::xml_node& node);
  /// A MapError about this element.
  MapError error(const pugi::xml_node& node, const std::string& problem) const;

  /// An int attribute; throws MapError naming the element when missing (and `required`) or not an int.
  int int_attribute(const pugi::xml_node& node, std::string_view name, int fallback, bool required) const;

 private:
  std::string text_;
  std::string source_;
  pugi::xml_document doc_;
};

/// Parses a whole string as an int (optional surrounding spaces); false when it is not one.
bool parse_int(std::string_view text, int& out);
/// Parses a whole string as a finite double (optional surrounding spaces); false when it is not one.
bool parse_double(std::string_view text, double& out);

}  // namespace rcrs::map::detail
