#pragma once
// The length unit of a design: the guide's coordinates, ℓ, every deviation
// and every exported size are in it. Wire mesh is specified in millimetres or
// inches (wire pitch, roll width) while scans arrive in whatever the scanner
// wrote, so a guide says what its numbers mean and exports convert once, at
// the file boundary (a DXF's $INSUNITS, an SVG's millimetres).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wm {

enum class LengthUnit { Millimetre, Centimetre, Metre, Inch };

// "mm", "cm", "m", "in": the symbols files and messages use.
const char* unitSymbol(LengthUnit unit);
// How many millimetres one unit is (mm 1, cm 10, m 1000, in 25.4).
double millimetresPer(LengthUnit unit);
// Factor that turns lengths in `from` into lengths in `to`.
inline double unitConversion(LengthUnit from, LengthUnit to) { return millimetresPer(from) / millimetresPer(to); }

// Reads a symbol or a name, case-insensitive: mm, millimetre(s), millimeter(s),
// cm, m, metre(s), meter(s), in, inch, inches, ". nullopt for anything else.
std::optional<LengthUnit> parseLengthUnit(std::string_view text);
// The same, throwing WireMeshError(Usage) "<what>: unknown unit 'X' (use mm, cm, m or in)".
LengthUnit lengthUnitOrThrow(std::string_view text, const std::string& what);
// "mm, cm, m or in", for help texts and messages.
std::string knownUnitsText();
const std::vector<LengthUnit>& allLengthUnits();

// A length the user typed, in `designUnit`: "1200" (already in it), "1.2 m",
// "1200mm", "48in". Throws WireMeshError(Usage) "<what>: …" for anything
// that is not a finite number with an optional known unit.
double parseLengthIn(std::string_view text, LengthUnit designUnit, const std::string& what);

// A length as messages show it: six significant digits and the symbol ("2.5 mm").
std::string lengthText(double value, LengthUnit unit);

// The unit a mesh file declares in its comments, if any: an OBJ/OFF line
// "# unit: m" (or "# units = millimeters"), a PLY header "comment unit mm", an
// STL header or solid name with "UNITS=mm". Only the first 64 KiB are looked
// at (headers), so a 2 GiB scan is not read twice.
std::optional<LengthUnit> declaredUnit(std::string_view fileBytes);

}  // namespace wm
