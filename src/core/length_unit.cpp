#include "core/length_unit.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.h"
#include "core/format.h"

namespace wm {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

const char* unitSymbol(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Millimetre: return "mm";
    case LengthUnit::Centimetre: return "cm";
    case LengthUnit::Metre: return "m";
    case LengthUnit::Inch: return "in";
  }
  return "mm";
}

double millimetresPer(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Millimetre: return 1.0;
    case LengthUnit::Centimetre: return 10.0;
    case LengthUnit::Metre: return 1000.0;
    case LengthUnit::Inch: return 25.4;
  }
  return 1.0;
}

const std::vector<LengthUnit>& allLengthUnits() {
  static const std::vector<LengthUnit> all{LengthUnit::Millimetre, LengthUnit::Centimetre, LengthUnit::Metre,
                                           LengthUnit::Inch};
  return all;
}

std::optional<LengthUnit> parseLengthUnit(std::string_view text) {
  const std::string t = lower(text);
  if (t == "mm" || t == "millimetre" || t == "millimetres" || t == "millimeter" || t == "millimeters")
    return LengthUnit::Millimetre;
  if (t == "cm" || t == "centimetre" || t == "centimetres" || t == "centimeter" || t == "centimeters")
    return LengthUnit::Centimetre;
  if (t == "m" || t == "metre" || t == "metres" || t == "meter" || t == "meters") return LengthUnit::Metre;
  if (t == "in" || t == "inch" || t == "inches" || t == "\"") return LengthUnit::Inch;
  return std::nullopt;
}

std::string knownUnitsText() { return "mm, cm, m or in"; }

LengthUnit lengthUnitOrThrow(std::string_view text, const std::string& what) {
  if (const auto u = parseLengthUnit(text)) return *u;
  throw WireMeshError(ErrorKind::Usage,
                      what + ": unknown unit '" + std::string(text) + "' (use " + knownUnitsText() + ")");
}

double parseLengthIn(std::string_view text, LengthUnit designUnit, const std::string& what) {
  const std::string t(text);
  // The number (as files mean it: no locale), then an optional unit.
  size_t end = 0;
  while (end < t.size() && std::string_view("+-0123456789.eE").find(t[end]) != std::string_view::npos) ++end;
  // An exponent sign belongs to the number only after e/E ("1e-3m"); "2-in" is not a length.
  double value = 0;
  if (!parseDouble(std::string_view(t).substr(0, end), &value) || !std::isfinite(value))
    throw WireMeshError(ErrorKind::Usage, what + ": '" + t + "' is not a length (a number, optionally with mm, cm, m or in)");
  std::string rest = t.substr(end);
  rest.erase(0, rest.find_first_not_of(" \t"));
  rest.erase(rest.find_last_not_of(" \t") + 1);
  if (rest.empty()) return value;
  return value * unitConversion(lengthUnitOrThrow(rest, what), designUnit);
}

std::string lengthText(double value, LengthUnit unit) { return numberText(value) + " " + unitSymbol(unit); }

std::optional<LengthUnit> declaredUnit(std::string_view bytes) {
  bytes = bytes.substr(0, std::min<size_t>(bytes.size(), 64 * 1024));
  // Scan for the word "unit" or "units" followed by optional ':' or '=' and
  // a unit word; only inside comment-like places: a line starting with '#'
  // (OBJ, OFF), "comment" (PLY header) or "solid" (ASCII STL), or the 80-byte
  // binary STL header.
  auto scan = [](std::string_view line) -> std::optional<LengthUnit> {
    const std::string l = lower(line);
    for (size_t at = l.find("unit"); at != std::string::npos; at = l.find("unit", at + 1)) {
      if (at > 0 && isWordChar(l[at - 1])) continue;
      size_t k = at + 4;
      if (k < l.size() && l[k] == 's') ++k;
      if (k < l.size() && isWordChar(l[k])) continue;
      while (k < l.size() && (l[k] == ' ' || l[k] == '\t' || l[k] == ':' || l[k] == '=')) ++k;
      size_t e = k;
      while (e < l.size() && isWordChar(l[e])) ++e;
      if (const auto u = parseLengthUnit(std::string_view(l).substr(k, e - k))) return u;
    }
    return std::nullopt;
  };
  const bool binaryStl = bytes.size() >= 84 && lower(bytes.substr(0, 5)) != "solid";
  if (binaryStl) return scan(bytes.substr(0, 80));
  size_t pos = 0;
  for (int lineNo = 0; pos < bytes.size() && lineNo < 4000; ++lineNo) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    std::string_view line = bytes.substr(pos, end - pos);
    pos = end + 1;
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    const std::string head = lower(line.substr(0, std::min<size_t>(line.size(), 7)));
    auto startsWith = [&head](const char* w) { return head.rfind(w, 0) == 0; };
    if ((!line.empty() && line.front() == '#') || startsWith("comment") || startsWith("solid"))
      if (const auto u = scan(line)) return u;
    if (startsWith("end_hea")) break;  // PLY: the header is over
  }
  return std::nullopt;
}

}  // namespace wm
