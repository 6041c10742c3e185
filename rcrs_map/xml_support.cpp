#include "rcrs_map/xml_support.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>

namespace rcrs::map {

MapError::MapError(std::string file, std::string element, int line, const std::string& problem)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (element.empty() ? std::string() : element + ": ") + problem),
      file_(std::move(file)),
      element_(std::move(element)),
      line_(line) {}

}  // namespace rcrs::map

namespace rcrs::map::detail {

std::string_view local_name(const char* name) {
  std::string_view s(name);
  const auto colon = s.rfind(':');
  return colon == std::string_view::npos ? s : s.substr(colon + 1);
}

bool is(const pugi::xml_node& node, std::string_view name) {
  return node.type() == pugi::node_element && local_name(node.name()) == name;
}

pugi::xml_attribute attribute(const pugi::xml_node& node, std::string_view name) {
  for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute()) {
    if (local_name(a.name()) == name) return a;
  }
  return {};
}

namespace {

int line_at(const std::string& text, std::ptrdiff_t offset) {
  if (offset < 0 || static_cast<std::size_t>(offset) > text.size()) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

XmlDocument::XmlDocument(std::string text, std::string source)
    : text_(std::move(text)), source_(std::move(source)) {
  const pugi::xml_parse_result result =
      doc_.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    throw MapError(source_, "", line_at(text_, result.offset),
                   std::string("malformed XML: ") + result.description());
  }
  if (!doc_.document_element()) throw MapError(source_, "", 0, "no root element");
}

int XmlDocument::line_of(const pugi::xml_node& node) const {
  return line_at(text_, node.offset_debug());
}

std::string XmlDocument::describe(const pugi::xml_node& node) {
  auto one = [](const pugi::xml_node& n) {
    std::string out = n.name();
    pugi::xml_attribute a = attribute(n, "id");
    if (!a) a = attribute(n, "href");
    if (!a) a = attribute(n, "location");
    if (!a) a = n.first_attribute();
    if (a) out += std::string(" ") + a.name() + "=\"" + a.value() + "\"";
    return out;
  };
  std::string out = one(node);
  if (attribute(node, "id")) return out;
  // Name the nearest ancestor with an id too (the face of a directed edge, the node of its coordinates).
  for (pugi::xml_node p = node.parent(); p && p.type() == pugi::node_element; p = p.parent()) {
    if (attribute(p, "id")) return one(p) + " / " + out;
  }
  return out;
}

MapError XmlDocument::error(const pugi::xml_node& node, const std::string& problem) const {
  return MapError(source_, describe(node), line_of(node), problem);
}

int XmlDocument::int_attribute(const pugi::xml_node& node, std::string_view name, int fallback,
                               bool required) const {
  const pugi::xml_attribute a = attribute(node, name);
  if (!a) {
    if (required) throw error(node, "missing attribute " + std::string(name));
    return fallback;
  }
  int value = 0;
  if (!parse_int(a.value(), value)) {
    throw error(node, "attribute " + std::string(a.name()) + "=\"" + a.value() + "\" is not an integer");
  }
  return value;
}

bool parse_int(std::string_view text, int& out) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

bool parse_double(std::string_view text, double& out) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(out);
}

}  // namespace rcrs::map::detail
