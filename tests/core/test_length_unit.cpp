// Units: a guide says what its numbers are (from its file's own metadata, or
// the user), converting keeps the physical size, and the file writers keep
// the declaration so a round trip does not lose it.

#include <QTemporaryDir>

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/length_unit.h"
#include "design/example_guides.h"
#include "io/mesh_io.h"
#include "test_support.h"

using namespace wm;

class TestLengthUnit : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void conversionsKeepAPhysicalLength() {
    QCOMPARE(unitConversion(LengthUnit::Metre, LengthUnit::Millimetre), 1000.0);
    QCOMPARE(unitConversion(LengthUnit::Inch, LengthUnit::Millimetre), 25.4);
    QCOMPARE(unitConversion(LengthUnit::Centimetre, LengthUnit::Metre), 0.01);
    // Any there and back is the identity (to rounding).
    for (LengthUnit a : allLengthUnits())
      for (LengthUnit b : allLengthUnits())
        QVERIFY(std::abs(unitConversion(a, b) * unitConversion(b, a) - 1) < 1e-15);
  }

  void namesAndSymbolsAreRead() {
    for (LengthUnit u : allLengthUnits()) QCOMPARE(parseLengthUnit(unitSymbol(u)), std::optional<LengthUnit>(u));
    QCOMPARE(parseLengthUnit("Millimeters"), std::optional<LengthUnit>(LengthUnit::Millimetre));
    QCOMPARE(parseLengthUnit("METRE"), std::optional<LengthUnit>(LengthUnit::Metre));
    QCOMPARE(parseLengthUnit("inches"), std::optional<LengthUnit>(LengthUnit::Inch));
    QVERIFY(!parseLengthUnit("furlong"));
    QVERIFY(!parseLengthUnit(""));
    try {
      lengthUnitOrThrow("ft", "new: --unit");
      QFAIL("no error");
    } catch (const WireMeshError& e) {
      QCOMPARE(e.kind(), ErrorKind::Usage);
      QVERIFY(std::string(e.what()).find("'ft'") != std::string::npos);
      QVERIFY(std::string(e.what()).find("mm, cm, m or in") != std::string::npos);
    }
  }

  // Typed lengths: the number as files mean it (a point, whatever the
  // user's locale), then an optional unit.
  void typedLengthsAreReadWithTheirUnit() {
    QCOMPARE(parseLengthIn("1200", LengthUnit::Millimetre, "w"), 1200.0);
    QCOMPARE(parseLengthIn("1.2 m", LengthUnit::Millimetre, "w"), 1200.0);
    QCOMPARE(parseLengthIn("48in", LengthUnit::Inch, "w"), 48.0);
    QCOMPARE(parseLengthIn("2.54cm", LengthUnit::Inch, "w"), 1.0);
    QCOMPARE(parseLengthIn("1e3mm", LengthUnit::Metre, "w"), 1.0);
    for (const char* bad : {"", "m", "1,2 m", "wide", "1.2 furlong", "nan", "1e999"})
      WM_EXPECT_ERROR(parseLengthIn(bad, LengthUnit::Millimetre, "sheets: --roll-width"), ErrorKind::Usage, "sheets: --roll-width");
  }

  // What files say in their own words; a word that merely contains "unit"
  // ("community") or a unit past the header is not a declaration.
  void declaredUnitsAreFoundInHeadersOnly() {
    QCOMPARE(declaredUnit("# unit: m\nv 0 0 0\n"), std::optional<LengthUnit>(LengthUnit::Metre));
    QCOMPARE(declaredUnit("# Exported by X\n#  Units = millimeters\nv 0 0 0\n"), std::optional<LengthUnit>(LengthUnit::Millimetre));
    QCOMPARE(declaredUnit("ply\nformat ascii 1.0\ncomment unit in\nelement vertex 0\nend_header\n"),
             std::optional<LengthUnit>(LengthUnit::Inch));
    QCOMPARE(declaredUnit("solid part UNITS=cm\nfacet normal 0 0 1\n"), std::optional<LengthUnit>(LengthUnit::Centimetre));
    std::string binaryStl(84, '\0');
    binaryStl.replace(0, 20, "Made by CAD UNITS=in");
    QCOMPARE(declaredUnit(binaryStl), std::optional<LengthUnit>(LengthUnit::Inch));
    QVERIFY(!declaredUnit("# made by the community\nv 0 0 0\n"));
    QVERIFY(!declaredUnit("v 1 2 3\nf 1 2 3\n"));
    QVERIFY(!declaredUnit("ply\nformat ascii 1.0\nend_header\ncomment unit m\n"));  // past the header: data, not a declaration
    QVERIFY(!declaredUnit("# unit: parsecs\n"));
  }

  // Every writer keeps the unit and every reader finds it again.
  void guideFilesRoundTripTheirUnit() {
    GuideSurface g = makeExampleGuide("cap", 6);
    g.setUnit(LengthUnit::Inch);
    for (const char* ext : {".obj", ".off", ".ply", ".stl"}) {
      const std::string path = dir_.filePath(QString("cap") + ext).toStdString();
      writeGuideFile(g, path);
      const GuideSurface back = readGuideFile(path);
      QVERIFY2(back.unitDeclared(), ext);
      QCOMPARE(back.lengthUnit(), LengthUnit::Inch);
    }
    TriangleSoup bare = g.toSoup();
    bare.unit.reset();
    const std::string path = dir_.filePath("bare.obj").toStdString();
    writeTriangleSoup(path, bare);
    const GuideSurface back = readGuideFile(path);
    QVERIFY(!back.unitDeclared());
    QCOMPARE(back.lengthUnit(), LengthUnit::Millimetre);
  }

  void aScaledGuideIsTheSameShapeLarger() {
    GuideSurface g = makeExampleGuide("cap", 8);
    g.setUnit(LengthUnit::Metre);
    const GuideSurface s = scaledGuide(g, 2.5);
    QCOMPARE(s.vertexCount(), g.vertexCount());
    QCOMPARE(s.faceCount(), g.faceCount());
    QCOMPARE(s.lengthUnit(), LengthUnit::Metre);
    for (int v = 0; v < g.vertexCount(); ++v) QVERIFY((s.position(v) - 2.5 * g.position(v)).norm() < 1e-12);
    for (double bad : {0.0, -1.0, std::nan("")}) {
      try {
        (void)scaledGuide(g, bad);
        QFAIL("no error");
      } catch (const WireMeshError& e) {
        QCOMPARE(e.kind(), ErrorKind::Usage);
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestLengthUnit)
#include "test_length_unit.moc"
