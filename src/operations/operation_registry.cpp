#include "operations/operation.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>

#include "core/error.h"
#include "design/net_selection.h"
#include "design/weight_brush.h"
#include "document/commands.h"
#include "document/project_file.h"
#include "operations/design_tools.h"
#include "core/format.h"
#include "operations/document_actions.h"
#include "operations/net_operations.h"
#include "operations/paint_weights.h"
#include "solvers/backend/optimize_net.h"

namespace wm {
namespace {

constexpr double kNoBound = std::numeric_limits<double>::infinity();

// The unit symbols a recipe may name (core/length_unit.h).
std::vector<std::string> unitChoices() {
  std::vector<std::string> out;
  for (LengthUnit u : allLengthUnits()) out.push_back(unitSymbol(u));
  return out;
}

Vec3 vec3(const JsonReader& r, const QJsonObject& o, const QString& where, const char* key) {
  const std::vector<double> v = r.doubles(r.array(o, where, key), JsonReader::join(where, key));
  if (v.size() != 3) r.fail(JsonReader::join(where, key), "expected 3 numbers [x, y, z]");
  return Vec3(v[0], v[1], v[2]);
}

int curveIndex(const JsonReader& r, const Document& doc, const QString& where, const QString& name) {
  for (size_t k = 0; k < doc.curves().size(); ++k)
    if (doc.curves()[k].name == name.toStdString()) return static_cast<int>(k);
  r.fail(where, "no curve named '" + name + "' (define it with a \"curve\" operation first)");
}

// [[i, j], …] → parameter coordinates; `field` names the array in messages.
std::vector<std::array<int, 2>> paramPairs(const JsonReader& r, const QJsonArray& a, const QString& field) {
  std::vector<std::array<int, 2>> out;
  for (int k = 0; k < a.size(); ++k) {
    const QJsonArray c = a[k].toArray();
    if (!a[k].isArray() || c.size() != 2 || !c[0].isDouble() || !c[1].isDouble())
      r.fail(field + QStringLiteral("[%1]").arg(k), "expected [i, j]");
    out.push_back({c[0].toInt(), c[1].toInt()});
  }
  return out;
}

using T = OperationParameter::Type;

OperationParameter p(const char* name, T type, const char* help) {
  OperationParameter q;
  q.name = name;
  q.type = type;
  q.help = help;
  return q;
}

// Fields several operations share, declared once.
OperationParameter netField() { return p("net", T::Integer, "the net, from 0").byDefault("0").within(0, kNoBound); }
OperationParameter variantField() {
  return p("variant", T::String, "strict keeps γmax; relaxed allows relax × γmax more")
      .byDefault("strict")
      .oneOf({"strict", "relaxed"});
}
OperationParameter relaxField() {
  return p("relax", T::Number, "the relaxed variant’s slack").byDefault("the design’s relaxFraction").within(0, kNoBound);
}

// The net an operation names (0 by default), which must exist.
int netOf(const OperationContext& call) {
  const int net = call.op.contains("net") ? call.r.integer(call.op, call.where, "net") : 0;
  // An index past the design's nets is an impossible parameter, not malformed
  // input: a usage error, as out-of-range values are.
  if (net < 0 || net >= static_cast<int>(call.doc.nets().size()))
    throw WireMeshError(ErrorKind::Usage, (call.r.file() + ": " + JsonReader::join(call.where, "net")).toStdString() +
                                              ": there is no net " + std::to_string(net) + " (the design has " +
                                              std::to_string(call.doc.nets().size()) + ")");
  return net;
}

// Strict or relaxed limits (§4.2.1), as reflection and the translational tool read them.
ReflectionOptions limitsOf(const OperationContext& call) {
  ReflectionOptions ro;
  ro.shearLimit = call.doc.settings().shearLimit;
  if (call.r.string(call.op, call.where, "variant", "strict") == "relaxed") ro.variant = ReflectionVariant::Relaxed;
  ro.relaxFraction = call.r.numberOr(call.op, call.where, "relax", call.doc.settings().relaxFraction);
  return ro;
}

std::vector<Operation> makeRegistry() {
  std::vector<Operation> ops;
  auto add = [&ops](const char* name, const char* summary, std::vector<OperationParameter> parameters,
                    std::function<void(const OperationContext&)> run) {
    ops.push_back(Operation{name, summary, std::move(parameters), std::move(run)});
  };

  add("example", "A new design on a built-in example guide (File › New from example).",
      {p("name", T::String, "the example guide (wiremesh-cli new --help lists them)").required()},
      [](const OperationContext& call) {
        newDocumentWithExample(call.doc, call.r.string(call.op, call.where, "name").toStdString());
        call.log << "example " << call.r.string(call.op, call.where, "name").toStdString() << "\n";
      });

  add("open-guide", "Import a guide surface from OBJ, OFF, PLY or STL (File › Import guide).",
      {p("path", T::String, "the mesh file, relative to the recipe").required(),
       p("embed", T::Boolean, "store the guide inside the project instead of referencing the file").byDefault("false"),
       p("unit", T::String, "what the file’s numbers are in").byDefault("what the file declares, else mm").oneOf(unitChoices()),
       p("scale", T::Number, "multiplies every coordinate").byDefault("1").within(0, kNoBound),
       p("to", T::String, "convert to this unit on import").byDefault("the file’s unit").oneOf(unitChoices())},
      [](const OperationContext& call) {
        const QString path = QDir::cleanPath(call.base.absoluteFilePath(call.r.string(call.op, call.where, "path")));
        std::vector<std::string> warnings;
        GuideImportOptions options;
        if (call.op.contains("unit")) options.unit = parseLengthUnit(call.r.string(call.op, call.where, "unit").toStdString());
        if (call.op.contains("to")) options.convertTo = parseLengthUnit(call.r.string(call.op, call.where, "to").toStdString());
        options.scale = call.r.numberOr(call.op, call.where, "scale", 1.0);
        if (!(options.scale > 0)) call.r.fail(call.where + ".scale", "must be a positive number");
        importGuide(call.doc, path.toStdString(), &warnings, call.r.boolean(call.op, call.where, "embed", false), nullptr, options);
        for (const auto& w : warnings) call.log << w << "\n";
        call.log << "guide " << path.toStdString() << "\n";
      });

  add("open", "Go on from a saved project: its guide, curves, nets and weights (File › Open).",
      {p("path", T::String, "the .wmd file, relative to the recipe").required()}, [](const OperationContext& call) {
        const QString path = QDir::cleanPath(call.base.absoluteFilePath(call.r.string(call.op, call.where, "path")));
        openProject(call.doc, path);
        call.log << "opened " << path.toStdString() << ": " << call.doc.nets().size() << " net(s), " << call.doc.curves().size()
                 << " curve(s)\n";
      });

  add("scale", "Scale the whole design (guide, curves, nets, ℓ), or convert it to another unit at the same physical size (Edit › Scale design).",
      {p("factor", T::Number, "multiplies every length").byDefault("1, or the conversion with `to`").within(0, kNoBound),
       p("to", T::String, "the unit the design is converted to (its lengths multiplied by the conversion)").oneOf(unitChoices()),
       p("unit", T::String, "only relabel: the guide’s numbers are in this unit (no scaling)").oneOf(unitChoices())},
      [](const OperationContext& call) {
        if (call.op.contains("to") && call.op.contains("unit"))
          call.r.fail(call.where, "give either 'to' (convert) or 'unit' (relabel), not both");
        std::optional<LengthUnit> unit;
        double factor = call.r.numberOr(call.op, call.where, "factor", 1.0);
        if (!(factor > 0)) call.r.fail(call.where + ".factor", "must be a positive number");
        if (call.op.contains("to")) {
          unit = parseLengthUnit(call.r.string(call.op, call.where, "to").toStdString());
          factor *= conversionFactorTo(call.doc, *unit);
        } else if (call.op.contains("unit")) {
          unit = parseLengthUnit(call.r.string(call.op, call.where, "unit").toStdString());
        }
        scaleDesign(call.doc, factor, unit);
        call.log << "scaled by " << numberText(factor) << "; unit " << call.doc.guide()->unit() << ", ℓ = "
                 << numberText(call.doc.settings().edgeLength) << "\n";
      });

  add("settings",
      "Change the design settings: ℓ, γmax, w_fair, the iteration budget, the relaxed tools’ slack (Properties dock).",
      {p("edgeLength", T::Number, "ℓ, the wire segment length (model units)").byDefault("unchanged").within(0, kNoBound),
       p("shearLimitDeg", T::Number, "γmax, the shear limit, in degrees").byDefault("unchanged").within(0, 90),
       p("respectShearLimit", T::Boolean, "stop integration at cells beyond γmax").byDefault("unchanged"),
       p("fairnessWeight", T::Number, "w_fair of §4.2.4").byDefault("unchanged").within(0, kNoBound),
       p("iterations", T::Integer, "the optimizer’s iteration budget").byDefault("unchanged").within(0, 1e7),
       p("relaxFraction", T::Number, "the relaxed tools’ allowed violation (0.1: ten percent, §4.2.1)")
           .byDefault("unchanged")
           .within(0, kNoBound)},
      [](const OperationContext& call) {
        DesignSettings s = call.doc.settings();
        s.edgeLength = call.r.numberOr(call.op, call.where, "edgeLength", s.edgeLength);
        if (call.op.contains("shearLimitDeg")) s.shearLimit = call.r.number(call.op, call.where, "shearLimitDeg") * kPi / 180;
        s.respectShearLimit = call.r.boolean(call.op, call.where, "respectShearLimit", s.respectShearLimit);
        s.fairnessWeight = call.r.numberOr(call.op, call.where, "fairnessWeight", s.fairnessWeight);
        if (call.op.contains("iterations")) s.iterations = call.r.integer(call.op, call.where, "iterations");
        s.relaxFraction = call.r.numberOr(call.op, call.where, "relaxFraction", s.relaxFraction);
        call.doc.push(new SetSettingsCommand(&call.doc, s));
        call.log << "settings: ℓ = " << s.edgeLength << ", γmax = " << s.shearLimit * 180 / kPi << "°\n";
      });

  add("curve", "Draw a curve on the guide (§4.1): a plane section, a straightest geodesic or a projected polyline.",
      {p("name", T::String, "the curve’s name (integrate refers to it)").byDefault("\"curve N\""),
       p("plane", T::Object,
         "{\"origin\": [x, y, z], \"normal\": [x, y, z], \"near\": [x, y, z]}: the section through origin, the component nearest "
         "near"),
       p("geodesic", T::Object, "{\"start\": [x, y, z], \"direction\": [x, y, z], \"length\": L}"),
       p("polyline", T::Object, "{\"points\": [[x, y, z], …], \"closed\": false}: projected onto the guide"),
       p("anglesDeg", T::Numbers, "diagonal data for the zig-zag tool: an angle per segment (degrees)")},
      [](const OperationContext& call) {
        const auto ctx = guideContext(call.doc.state().guide);
        CurveRequest req;
        if (call.op.contains("plane")) {
          const QJsonObject p = call.r.object(call.op, call.where, "plane");
          req.kind = CurveRequest::Kind::PlaneSection;
          req.origin = vec3(call.r, p, call.where + ".plane", "origin");
          req.normal = vec3(call.r, p, call.where + ".plane", "normal");
          req.near = p.contains("near") ? vec3(call.r, p, call.where + ".plane", "near") : req.origin;
        } else if (call.op.contains("geodesic")) {
          const QJsonObject p = call.r.object(call.op, call.where, "geodesic");
          req.kind = CurveRequest::Kind::Geodesic;
          req.origin = vec3(call.r, p, call.where + ".geodesic", "start");
          req.direction = vec3(call.r, p, call.where + ".geodesic", "direction");
          req.length = call.r.number(p, call.where + ".geodesic", "length");
        } else if (call.op.contains("polyline")) {
          const QJsonObject p = call.r.object(call.op, call.where, "polyline");
          req.kind = CurveRequest::Kind::Polyline;
          const QJsonArray pts = call.r.array(p, call.where + ".polyline", "points");
          for (qsizetype m = 0; m < pts.size(); ++m) {
            if (!pts[m].isArray())
              call.r.fail(QStringLiteral("%1.polyline.points[%2]").arg(call.where).arg(m), "expected [x, y, z]");
            const std::vector<double> v =
                call.r.doubles(pts[m].toArray(), QStringLiteral("%1.polyline.points[%2]").arg(call.where).arg(m));
            if (v.size() != 3) call.r.fail(QStringLiteral("%1.polyline.points[%2]").arg(call.where).arg(m), "expected 3 numbers");
            req.points.emplace_back(v[0], v[1], v[2]);
          }
          req.closed = call.r.boolean(p, call.where + ".polyline", "closed", false);
        } else {
          call.r.fail(call.where, "needs one of 'plane', 'geodesic' or 'polyline'");
        }
        for (double d : call.r.doubles(call.r.array(call.op, call.where, "anglesDeg", true), call.where + ".anglesDeg"))
          req.angles.push_back(d * kPi / 180);
        const std::string name =
            call.r.string(call.op, call.where, "name", QString::fromStdString(freeLayerName(call.doc.state(), LayerKind::Curve, "curve")))
                .toStdString();
        GuideCurve c = buildCurve(*ctx->queries, req, call.doc.settings().edgeLength);
        call.log << "curve '" << name << "': " << curveKindName(c.kind) << ", " << c.points.size() << " points, length "
                 << c.length() << (c.closed ? ", closed" : "") << "\n";
        addCurve(call.doc, std::move(c), name);
      });

  add("integrate",
      "Integrate a Chebyshev net from curves (§3.3): Cauchy data (two curves), zig-zag (one), or a translation surface.",
      {p("method", T::String, "the integration").byDefault("cauchy").oneOf({"cauchy", "zigzag", "translation"}),
       p("curves", T::Strings, "the two curves of Cauchy or translation data, by name"),
       p("curve", T::String, "the curve of zig-zag data, by name"), p("name", T::String, "the net’s name").byDefault("\"net N\""),
       p("edgeLength", T::Number, "ℓ for this net (model units)").byDefault("the design’s ℓ").within(0, kNoBound),
       p("respectShearLimit", T::Boolean, "stop at cells beyond γmax").byDefault("the design’s"),
       p("maxExtent", T::Integer, "the largest |i|, |j| grown").byDefault("1000").within(0, 1e6),
       p("maxCells", T::Integer, "refuse data that could make more cells than this (estimated before integrating)")
           .byDefault("1000000")
           .within(1, static_cast<double>(kMaxNetCells)),
       p("angleDeg", T::Number, "the zig-zag’s constant angle (degrees)"),
       p("anglesDeg", T::Numbers, "the zig-zag’s angle per segment (degrees)"),
       p("at", T::Point, "Cauchy: start at the crossing nearest this point, where the curves cross more than once")
           .byDefault("the first crossing along the first curve")},
      [](const OperationContext& call) {
        IntegrationRequest req;
        const QString method = call.r.string(call.op, call.where, "method", "cauchy");
        if (!integrationMethodFromName(method.toStdString(), &req.method))
          call.r.fail(call.where + ".method", "expected \"cauchy\", \"zigzag\" or \"translation\", got '" + method + "'");
        if (req.method == IntegrationMethod::ZigZag) {
          req.curveA = curveIndex(call.r, call.doc, call.where + ".curve", call.r.string(call.op, call.where, "curve"));
        } else {
          const QJsonArray cs = call.r.array(call.op, call.where, "curves");
          if (cs.size() != 2 || !cs[0].isString() || !cs[1].isString())
            call.r.fail(call.where + ".curves", "expected two curve names");
          req.curveA = curveIndex(call.r, call.doc, call.where + ".curves[0]", cs[0].toString());
          req.curveB = curveIndex(call.r, call.doc, call.where + ".curves[1]", cs[1].toString());
        }
        req.options = integrationOptionsFrom(call.doc.settings());
        req.options.edgeLength = call.r.numberOr(call.op, call.where, "edgeLength", req.options.edgeLength);
        req.options.respectShearLimit = call.r.boolean(call.op, call.where, "respectShearLimit", req.options.respectShearLimit);
        if (call.op.contains("maxExtent")) req.options.maxExtent = call.r.integer(call.op, call.where, "maxExtent");
        if (call.op.contains("maxCells")) req.options.maxCells = call.r.integer(call.op, call.where, "maxCells");
        if (call.op.contains("at")) req.options.cauchyAt = vec3(call.r, call.op, call.where, "at");
        if (call.op.contains("angleDeg")) req.options.angle = call.r.number(call.op, call.where, "angleDeg") * kPi / 180;
        for (double d : call.r.doubles(call.r.array(call.op, call.where, "anglesDeg", true), call.where + ".anglesDeg"))
          req.options.angles.push_back(d * kPi / 180);
        const auto ctx = req.method == IntegrationMethod::Translation ? nullptr : guideContext(call.doc.state().guide);
        const IntegrationResult res = runIntegration(call.doc.state(), ctx.get(), req);
        const std::string name =
            call.r.string(call.op, call.where, "name", QString::fromStdString(freeLayerName(call.doc.state(), LayerKind::Net, "net")))
                .toStdString();
        addIntegratedNet(call.doc, res, name);
        call.log << "integrate (" << method.toStdString() << ") → net '" << name << "': " << res.summary() << "\n";
        for (const auto& note : res.notes) call.log << "  note: " << note << "\n";
      });

  add("reflect", "Add material by reflection (§4.2.1): corner inclusions p1 + p2 − p and mirrored boundary edges.",
      {netField(), p("boundary", T::Boolean, "reflect at every boundary slot").byDefault("false"),
       p("cells", T::Cells, "the slots to fill, by (i, j)"), variantField(), relaxField()},
      [](const OperationContext& call) {
        const int net = netOf(call);
        std::vector<std::array<int, 2>> ij;
        if (call.r.boolean(call.op, call.where, "boundary", false)) {
          ij = boundarySlots(call.doc.nets()[net].net);
        } else {
          ij = paramPairs(call.r, call.r.array(call.op, call.where, "cells"), call.where + ".cells");
        }
        const ReflectionOptions ro = limitsOf(call);
        const ReflectionResult res = reflectInDocument(call.doc, net, ij, ro);
        call.log << "reflect (" << (ro.variant == ReflectionVariant::Relaxed ? "relaxed" : "strict") << ") net " << net << ": "
                 << res.made << " cells made, " << res.refused.size() << " refused\n";
        for (size_t k = 0; k < std::min<size_t>(res.refused.size(), 5); ++k) call.log << "  refused " << res.refused[k] << "\n";
      });

  add("translate", "Add material with the translational surface tool (§4.2.1): a boundary run swept along a profile curve.",
      {netField(), p("curve", T::String, "the profile curve, by name").required(),
       p("side", T::String, "the boundary side to extend").oneOf({"+i", "-i", "+j", "-j"}),
       p("edge", T::Cells, "[[i, j], [i + 1, j]] or [[i, j], [i, j + 1]]: one boundary wire edge of the run"),
       p("rows", T::Integer, "the most rows to add").byDefault("as many as the profile gives"), variantField(), relaxField()},
      [](const OperationContext& call) {
        const int net = netOf(call);
        const ChebyshevNet& n = call.doc.nets()[net].net;
        const int curve = curveIndex(call.r, call.doc, call.where + ".curve", call.r.string(call.op, call.where, "curve"));
        std::optional<BoundaryRun> run;
        if (call.op.contains("edge")) {
          const std::vector<std::array<int, 2>> ends =
              paramPairs(call.r, call.r.array(call.op, call.where, "edge"), call.where + ".edge");
          if (ends.size() != 2 || std::abs(ends[1][0] - ends[0][0]) + std::abs(ends[1][1] - ends[0][1]) != 1)
            call.r.fail(call.where + ".edge",
                        "expected the two ends of one wire edge, [[i, j], [i + 1, j]] or [[i, j], [i, j + 1]]");
          const auto lo = std::min(ends[0], ends[1]);
          const WireDirection d = ends[0][1] == ends[1][1] ? WireDirection::AlongI : WireDirection::AlongJ;
          run = boundaryRunAt(n, d, lo[0], lo[1]);
          if (!run) call.r.fail(call.where + ".edge", "that edge is not on the net's boundary");
        } else {
          const QString side = call.r.string(call.op, call.where, "side");
          const std::map<QString, std::pair<WireDirection, int>> sides = {{"+j", {WireDirection::AlongI, 1}},
                                                                          {"-j", {WireDirection::AlongI, -1}},
                                                                          {"+i", {WireDirection::AlongJ, 1}},
                                                                          {"-i", {WireDirection::AlongJ, -1}}};
          const auto it = sides.find(side);
          if (it == sides.end())
            call.r.fail(call.where + ".side", "expected \"+i\", \"-i\", \"+j\" or \"-j\", got '" + side + "'");
          for (const BoundaryRun& b : boundaryRuns(n))  // longest first
            if (b.direction == it->second.first && b.outward == it->second.second) {
              run = b;
              break;
            }
          if (!run) call.r.fail(call.where + ".side", "the net has no boundary on the " + side + " side");
        }
        TranslationOptions to;
        to.limits = limitsOf(call);
        if (call.op.contains("rows")) to.maxRows = call.r.integer(call.op, call.where, "rows");
        const std::string runText = run->describe();
        const TranslationResult res = translateInDocument(call.doc, net, *run, curve, to);
        call.log << "translate net " << net << " from " << runText << " along '" << call.doc.curves()[curve].name
                 << "': " << res.made << " cells in up to " << res.rows << " rows, " << res.refused.size()
                 << " columns stopped (the profile gives " << res.profileSamples << " chords)\n";
        for (size_t k = 0; k < std::min<size_t>(res.refused.size(), 5); ++k) call.log << "  stopped " << res.refused[k] << "\n";
      });

  add("cut", "Cut cells out of a net (§4.2.2): wires stay while they bound a live cell.",
      {netField(), p("cells", T::Cells, "the cells by (i, j)"),
       p("rect", T::Integers, "[i0, j0, i1, j1]: the cells of [i0, i1) × [j0, j1)"),
       p("cellIndices", T::Integers, "cells by index (overlapping copies of one (i, j))")},
      [](const OperationContext& call) {
        const int net = call.op.contains("net") ? call.r.integer(call.op, call.where, "net") : 0;
        std::vector<std::array<int, 2>> ij;
        const std::vector<int> ids =
            call.r.ints(call.r.array(call.op, call.where, "cellIndices", true), call.where + ".cellIndices");
        if (call.op.contains("rect")) {
          const std::vector<int> b = call.r.ints(call.r.array(call.op, call.where, "rect"), call.where + ".rect");
          if (b.size() != 4 || b[2] < b[0] || b[3] < b[1] || (double(b[2]) - b[0]) * (double(b[3]) - b[1]) > 1e8)
            call.r.fail(call.where + ".rect", "expected [i0, j0, i1, j1] with i0 ≤ i1, j0 ≤ j1 (at most 10^8 cells)");
          ij = NetSelection::rectangle(b[0], b[1], b[2], b[3]).cellList();
        } else if (call.op.contains("cells") || ids.empty()) {
          ij = paramPairs(call.r, call.r.array(call.op, call.where, "cells"), call.where + ".cells");
        }
        const int n = cutCellsInDocument(call.doc, net, ij, ids);
        call.log << "cut " << n << " of " << ij.size() + ids.size() << " cells of net " << net << "; "
                 << overlappingCells(call.doc.nets()[net].net).size() << " cells in parametric overlaps\n";
      });

  add("subdivide", "Subdivide a net (§4.2.5): ℓ → ℓ/2, every cell into four.", {netField()}, [](const OperationContext& call) {
    const int net = call.op.contains("net") ? call.r.integer(call.op, call.where, "net") : 0;
    subdivideInDocument(call.doc, net);
    call.log << "subdivide net " << net << ": ℓ = " << call.doc.nets()[net].net.edgeLength() << ", "
             << call.doc.nets()[net].net.liveCellCount() << " live cells\n";
  });

  add("paint", "Paint closeness weights W on the guide (§4.2.4): one brush stroke, one undo step.",
      {p("points", T::Points, "the stroke’s polyline (projected onto the guide)").required(),
       p("radius", T::Number, "the brush radius (model units)").required().within(0, kNoBound),
       p("strength", T::Number, "W per dab at the centre (add, subtract); blend in [0, 1] (smooth)")
           .byDefault("0.5")
           .within(0, kNoBound),
       p("mode", T::String, "how a dab changes W").byDefault("add").oneOf({"add", "subtract", "smooth"}),
       p("maxWeight", T::Number, "W stays within [0, maxWeight]").byDefault("100").within(0, kNoBound)},
      [](const OperationContext& call) {
        WeightBrush b;
        b.radius = call.r.number(call.op, call.where, "radius");
        b.strength = call.r.numberOr(call.op, call.where, "strength", b.strength);
        b.maxWeight = call.r.numberOr(call.op, call.where, "maxWeight", b.maxWeight);
        const QString mode = call.r.string(call.op, call.where, "mode", "add");
        if (!brushModeFromName(mode.toStdString(), &b.mode))
          call.r.fail(call.where + ".mode", "expected \"add\", \"subtract\" or \"smooth\", got '" + mode + "'");
        const QJsonArray pts = call.r.array(call.op, call.where, "points");
        std::vector<Vec3> points;
        for (qsizetype m = 0; m < pts.size(); ++m) {
          const QString at = QStringLiteral("%1.points[%2]").arg(call.where).arg(m);
          if (!pts[m].isArray()) call.r.fail(at, "expected [x, y, z]");
          const std::vector<double> v = call.r.doubles(pts[m].toArray(), at);
          if (v.size() != 3) call.r.fail(at, "expected 3 numbers");
          points.emplace_back(v[0], v[1], v[2]);
        }
        const int n = paintStroke(call.doc, points, b);
        call.log << "paint (" << mode.toStdString() << ", radius " << b.radius << ", strength " << b.strength << "): " << n
                 << " guide vertices changed\n";
      });

  add("optimize", "Run the global optimizer on a net (§4.2.4); an infeasible result fails unless accepted.",
      {netField(), p("backend", T::String, "the solver backend (wiremesh-cli backends lists them)").byDefault("admm"),
       p("iterations", T::Integer, "the iteration count, at most").byDefault("the design’s").within(0, 1e7),
       p("wfair", T::Number, "w_fair, the fairness weight").byDefault("the design’s").within(0, kNoBound),
       p("shearLimitDeg", T::Number, "γmax, the shear limit, in degrees").byDefault("the design’s").within(0, 90),
       p("anderson", T::Boolean, "Anderson acceleration (ADMM)").byDefault("true"),
       p("edgeTolerance", T::Number, "the relative edge error that counts as feasible").byDefault("0.001").within(0, kNoBound),
       p("shearToleranceDeg", T::Number, "the shear violation that counts as feasible (degrees)")
           .byDefault("0.1")
           .within(0, kNoBound),
       p("timeLimit", T::Number, "the time limit in seconds (0: none)").byDefault("0").within(0, kNoBound),
       p("threads", T::Integer, "the solver’s thread count (0: every core)").byDefault("0").within(0, 1024),
       p("penalty", T::Number, "the ADMM penalty μ").byDefault("10 × (closeness + fairness weights)").within(0, kNoBound),
       p("acceptInfeasible", T::Boolean, "keep an infeasible result instead of failing").byDefault("false"),
       p("polish", T::Boolean, "the final constraint polish").byDefault("true"),
       p("clearance", T::Number, "the wires’ clearance δ as a multiple of ℓ (ADMM; 0: off)").byDefault("0.1").within(0, kNoBound),
       p("options", T::Object, "{\"KEY\": number, …}: backend options by key (wiremesh-cli backends lists them)")},
      [](const OperationContext& call) {
        const OptimizeRequest req = optimizeRequestOf(call);
        const bool acceptInfeasible = call.r.boolean(call.op, call.where, "acceptInfeasible", false);
        const OptimizeOutcome out = runOptimization(call.doc.state(), req);
        // Feasible or told (§4.2.4's constraints are the product): a recipe stops
        // on a result outside the tolerances unless it says it accepts one.
        if (!out.feasible() && !acceptInfeasible)
          throw WireMeshError(ErrorKind::Infeasible, call.where.toStdString() + ": optimize ended infeasible after " +
                                                         std::to_string(out.result.iterations) + " iterations (" +
                                                         out.result.stopReason + "): " + out.infeasibility() +
                                                         "; raise \"iterations\" or set \"acceptInfeasible\": true");
        applyOptimization(call.doc, req.net, out);
        const SolverMetrics& m = out.result.history.back();
        call.log << "optimize net " << req.net << " (" << req.backend << "): " << out.result.iterations << " iterations ("
                 << out.result.stopReason << "), max edge error " << 100 * m.maxEdgeError << "%, shear violation "
                 << m.maxShearViolationDeg << "°, mean deviation " << m.meanDeviation
                 << (out.feasible() ? "" : " — INFEASIBLE, accepted") << "\n";
      });

  add("save", "Save the design (File › Save): atomic, the old file is kept if the write fails.",
      {p("path", T::String, "the .wmd file, relative to the recipe").required()}, [](const OperationContext& call) {
        const QString given = call.r.string(call.op, call.where, "path");
        const QString path = call.pathsFromRecipe ? recipeWritePath(call.base, given, call.overwriteAnything)
                                                  : QDir::cleanPath(call.base.absoluteFilePath(given));
        saveDocument(call.doc, path);
        if (call.saved) *call.saved = path;
        call.log << "saved " << path.toStdString() << "\n";
      });

  return ops;
}

// Edit distance (case-insensitive, byte-wise), for "did you mean" on a
// misspelt field. Bytes go to tolower as unsigned char: a field written
// "γmax" has bytes above 127, which as a negative char would be undefined.
bool sameLetter(char x, char y) {
  return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
}

int editDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (sameLetter(a[i - 1], b[j - 1]) ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

bool isArrayOf(const QJsonValue& v, const std::function<bool(const QJsonValue&)>& element) {
  if (!v.isArray()) return false;
  for (const QJsonValue& e : v.toArray())
    if (!element(e)) return false;
  return true;
}

bool isFiniteNumber(const QJsonValue& v) { return v.isDouble() && std::isfinite(v.toDouble()); }
bool isWhole(const QJsonValue& v) {
  return isFiniteNumber(v) && v.toDouble() == std::floor(v.toDouble()) && std::abs(v.toDouble()) <= 2e9;
}
bool isTriple(const QJsonValue& v) { return isArrayOf(v, isFiniteNumber) && v.toArray().size() == 3; }
bool isPair(const QJsonValue& v) { return isArrayOf(v, isWhole) && v.toArray().size() == 2; }

bool hasType(const QJsonValue& v, T type) {
  switch (type) {
    case T::Integer:
      return isWhole(v);
    case T::Number:
      return isFiniteNumber(v);
    case T::Boolean:
      return v.isBool();
    case T::String:
      return v.isString();
    case T::Point:
      return isTriple(v);
    case T::Points:
      return isArrayOf(v, isTriple);
    case T::Cells:
      return isArrayOf(v, isPair);
    case T::Integers:
      return isArrayOf(v, isWhole);
    case T::Numbers:
      return isArrayOf(v, isFiniteNumber);
    case T::Strings:
      return isArrayOf(v, [](const QJsonValue& e) { return e.isString(); });
    case T::Object:
      return v.isObject();
  }
  return false;
}

// What one element of an array type is (nullptr: not an array type).
const char* elementTypeName(T type) {
  switch (type) {
    case T::Points:
      return "[x, y, z]";
    case T::Cells:
      return "[i, j]";
    case T::Integers:
      return "an integer";
    case T::Numbers:
      return "a number";
    case T::Strings:
      return "a string";
    default:
      return nullptr;
  }
}

std::string boundText(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

const char* operationParameterTypeName(OperationParameter::Type t) {
  switch (t) {
    case T::Integer:
      return "integer";
    case T::Number:
      return "number";
    case T::Boolean:
      return "true or false";
    case T::String:
      return "text";
    case T::Point:
      return "[x, y, z]";
    case T::Points:
      return "[[x, y, z], …]";
    case T::Cells:
      return "[[i, j], …]";
    case T::Integers:
      return "[n, …]";
    case T::Numbers:
      return "[x, …]";
    case T::Strings:
      return "[\"name\", …]";
    case T::Object:
      return "object";
  }
  return "value";
}

const OperationParameter* Operation::parameter(const std::string& n) const {
  for (const OperationParameter& q : parameters)
    if (q.name == n) return &q;
  return nullptr;
}

const std::vector<Operation>& operationRegistry() {
  static const std::vector<Operation> registry = makeRegistry();
  return registry;
}

const Operation* findOperation(const std::string& name) {
  for (const Operation& o : operationRegistry())
    if (o.name == name) return &o;
  return nullptr;
}

std::string operationNames() {
  std::string out;
  for (const Operation& o : operationRegistry()) out += (out.empty() ? "" : ", ") + o.name;
  return out;
}

void validateOperationFields(const Operation& operation, const JsonReader& r, const QJsonObject& op, const QString& where) {
  for (auto it = op.begin(); it != op.end(); ++it) {
    const std::string key = it.key().toStdString();
    if (key == "op") continue;
    const OperationParameter* q = operation.parameter(key);
    const QString field = JsonReader::join(where, key.c_str());
    if (!q) {
      std::string known, close;
      int best = 3;
      for (const OperationParameter& d : operation.parameters) {
        known += (known.empty() ? "" : ", ") + d.name;
        const int e = editDistance(key, d.name);
        if (e < best) best = e, close = d.name;
      }
      r.fail(field, QString::fromStdString("\"" + operation.name + "\" has no field '" + key + "'" +
                                           (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                                           "; its fields: " + (known.empty() ? "none" : known)));
    }
    const QJsonValue v = it.value();
    if (!hasType(v, q->type)) {
      // Name the first bad element of an array ("cells[3]: expected [i, j]").
      const char* element = elementTypeName(q->type);
      if (element && v.isArray()) {
        const QJsonArray items = v.toArray();
        for (qsizetype k = 0; k < items.size(); ++k) {
          QJsonArray one{items[k]};
          if (!hasType(one, q->type))
            r.fail(QStringLiteral("%1[%2]").arg(field).arg(k), QStringLiteral("expected %1").arg(element));
        }
      }
      r.fail(field, QStringLiteral("expected %1").arg(operationParameterTypeName(q->type)));
    }
    if (q->type == T::Integer || q->type == T::Number) {
      const double x = v.toDouble();
      if (x < q->minimum || x > q->maximum) {
        // An impossible value, not malformed JSON: a usage error, as the
        // settings' own checks answer (the CLI's exit code 2).
        const std::string range = q->maximum == kNoBound    ? "at least " + boundText(q->minimum)
                                  : q->minimum == -kNoBound ? "at most " + boundText(q->maximum)
                                                            : "within " + boundText(q->minimum) + "…" + boundText(q->maximum);
        throw WireMeshError(ErrorKind::Usage, (r.file() + ": " + field).toStdString() + ": expected " + range + " (" + q->help +
                                                  "), got " + boundText(x));
      }
    }
    if (!q->choices.empty() && std::find(q->choices.begin(), q->choices.end(), v.toString().toStdString()) == q->choices.end()) {
      std::string list;
      for (size_t k = 0; k < q->choices.size(); ++k)
        list += (k == 0 ? "\"" : k + 1 == q->choices.size() ? " or \"" : ", \"") + q->choices[k] + "\"";
      r.fail(field, QString::fromStdString("expected " + list + ", got '" + v.toString().toStdString() + "'"));
    }
  }
  for (const OperationParameter& q : operation.parameters)
    if (q.isRequired && !op.contains(QString::fromStdString(q.name)))
      r.fail(where, QString::fromStdString("missing field '" + q.name + "'"));
}

QString recipeWritePath(const QDir& base, const QString& relative, bool overwriteAnything) {
  auto refuse = [&](const QString& why) {
    throw WireMeshError(ErrorKind::Usage, ("a recipe may not write '" + relative + "': " + why).toStdString());
  };
  if (QDir::isAbsolutePath(relative)) refuse("paths in a recipe are relative to its folder (give -o to save elsewhere)");
  const QString folder = QDir::cleanPath(base.absolutePath());
  const QString path = QDir::cleanPath(base.absoluteFilePath(relative));
  if (!path.startsWith(folder + "/")) refuse("it lies outside the recipe's folder (give -o to save elsewhere)");
  if (QFileInfo(path).suffix().toLower() != "wmd") refuse("a recipe saves projects (.wmd) only");
  if (QFileInfo::exists(path) && !overwriteAnything) {
    // A project says so in its "format" field (anywhere: the keys are sorted).
    bool isProject = false;
    QFile f(path);
    if (QFileInfo(path).isFile() && f.open(QIODevice::ReadOnly)) {
      const QByteArray mark = "\"format\":\"wiremesh-project\"";
      QByteArray tail;
      while (!isProject && !f.atEnd()) {
        const QByteArray chunk = tail + f.read(1 << 20);
        isProject = chunk.contains(mark);
        tail = chunk.right(mark.size());
      }
    }
    if (!isProject) refuse("it exists and is not a WireMesh project (run --force to replace it)");
  }
  return path;
}

void runOperation(const Operation& operation, const OperationContext& call) {
  validateOperationFields(operation, call.r, call.op, call.where);
  operation.run(call);
}

OptimizeRequest optimizeRequestOf(const OperationContext& call) {
  const JsonReader& r = call.r;
  const QJsonObject& op = call.op;
  const QString& where = call.where;
  OptimizeRequest req = optimizeRequestFrom(call.doc.settings());
  req.net = netOf(call);
  if (op.contains("iterations")) req.solver.maxIterations = r.integer(op, where, "iterations");
  req.problem.fairnessWeight = r.numberOr(op, where, "wfair", req.problem.fairnessWeight);
  if (op.contains("shearLimitDeg")) req.problem.shearLimit = r.number(op, where, "shearLimitDeg") * kPi / 180;
  if (op.contains("backend")) req.backend = r.string(op, where, "backend").toStdString();
  req.solver.edgeTolerance = r.numberOr(op, where, "edgeTolerance", req.solver.edgeTolerance);
  req.solver.shearToleranceDeg = r.numberOr(op, where, "shearToleranceDeg", req.solver.shearToleranceDeg);
  req.solver.timeLimitSeconds = r.numberOr(op, where, "timeLimit", req.solver.timeLimitSeconds);
  if (op.contains("threads")) req.solver.threads = r.integer(op, where, "threads");
  req.solver.polish = r.boolean(op, where, "polish", req.solver.polish);
  // Backend options by key; the named fields are the common ones.
  if (op.contains("options")) {
    const QJsonObject o = r.object(op, where, "options");
    for (auto it = o.begin(); it != o.end(); ++it)
      req.solver.backendOptions[it.key().toStdString()] = r.number(o, where + ".options", it.key().toUtf8().constData());
  }
  if (op.contains("anderson")) req.solver.backendOptions["anderson"] = r.boolean(op, where, "anderson", true) ? 1 : 0;
  if (op.contains("penalty")) req.solver.backendOptions["penalty"] = r.number(op, where, "penalty");
  if (op.contains("clearance")) req.solver.backendOptions["clearance"] = r.number(op, where, "clearance");
  return req;
}

std::string operationHelp(const Operation& o) {
  std::ostringstream out;
  out << o.name << ": " << o.summary << "\n";
  for (const OperationParameter& q : o.parameters) {
    out << "  " << q.name << " (" << operationParameterTypeName(q.type);
    if (q.isRequired) out << ", required";
    if (!q.choices.empty()) {
      out << ": ";
      for (size_t k = 0; k < q.choices.size(); ++k) out << (k ? " | " : "") << q.choices[k];
    }
    if ((q.type == T::Integer || q.type == T::Number) && (q.minimum != -kNoBound || q.maximum != kNoBound)) {
      out << ", " << (q.minimum == -kNoBound ? "…" : boundText(q.minimum)) << " to "
          << (q.maximum == kNoBound ? "…" : boundText(q.maximum));
    }
    if (!q.defaultText.empty()) out << ", default " << q.defaultText;
    out << "): " << q.help << "\n";
  }
  return out.str();
}

}  // namespace wm
