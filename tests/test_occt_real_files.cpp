#include <boost/test/unit_test.hpp>

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Shape.hxx>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "castel/bounding_box.hpp"
#include "castel/bspline.hpp"
#include "castel/error.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "support_bspline.hpp"
#include "support_files.hpp"
#include "support_occt.hpp"

// Every B-spline edge of the real STEP, IGES and BREP files (../shared/data/real and
// Debian's occt-misc samples): castel's D0..D3 against Geom_BSplineCurve's (LocalD3, one
// sided) at both ends of every knot span and 15 points inside it, and a bit-for-bit round
// trip through OCCT.
//
// Errors are lengths relative to a size. The k-th derivative on a span of length h is
// multiplied by h^k (p-k)!/p! first: a degree p span whose poles lie in a box of diagonal S
// has |C^(k)| <= p!/(p-k)! 2^(k-1) S / h^k (the derivative curves' poles, The NURBS Book
// eq. 3.8), so every order is measured against what it can reach. The size is
// S0 = max(S, largest |coordinate| / 512): no double lies closer to a point than half an
// ulp of its coordinates, and 1e-12 S0 is at least 9 ulps of the largest one. The limit is
// 1e-12 of S0 for D0..D3.
//
// Where castel and OCCT differ by more, a third evaluation in long double (the derivative
// curves' poles, The NURBS Book A3.3, each by de Boor's triangle, with the quotient rule of
// A4.2; its own rounding is about p 2^-64 relative, 1e-18) decides: castel must be within
// the limit of it everywhere, and OCCT must be the one further from it.
//
// The derivatives do not depend on where the curve lies, so D1..D3 are also held to 1e-12
// of S alone. (castel's basis-function sum once multiplied whole coordinates, and its error
// grew with |coordinate| / S: 4e-8 on napa_hull_patches.igs, whose small curves lie far
// from the origin; it now sums about the span's first pole.)

using namespace castel;
namespace fs = std::filesystem;

namespace {

constexpr double limit = 1e-12;

using LongVec = std::array<long double, 4>;  // (w x, w y, w z, w)

// C, C', C'', C''' at t on castel's flat span s (u_s <= t <= u_s+1), in long double, by a
// route independent of OCCT (BSpline::derivatives takes the same one in double-double).
std::array<std::array<long double, 3>, 4> long_double_derivatives(const BSpline<3>& c, double t, int s) {
  const int p = c.degree();
  const auto& u = c.knots();
  const auto U = [&](int i) { return static_cast<long double>(u[static_cast<std::size_t>(i)]); };
  const long double x = t;
  // a[k][j]: the homogeneous poles of the k-th derivative curve that act on span s.
  std::array<std::vector<LongVec>, 4> a;
  for (int j = 0; j <= p; ++j) {
    const int i = s - p + j;
    const Vec3& P = c.poles()[static_cast<std::size_t>(i)];
    const long double w = c.weight(i);
    a[0].push_back({w * P[0], w * P[1], w * P[2], w});
  }
  for (int k = 1; k <= std::min(3, p); ++k)
    for (int j = 0; j + k <= p; ++j) {
      const int i = s - p + j;
      const long double f = static_cast<long double>(p - k + 1) / (U(i + p + 1) - U(i + k));
      LongVec q;
      for (std::size_t m = 0; m < 4; ++m)
        q[m] = f * (a[static_cast<std::size_t>(k - 1)][static_cast<std::size_t>(j + 1)][m] -
                    a[static_cast<std::size_t>(k - 1)][static_cast<std::size_t>(j)][m]);
      a[static_cast<std::size_t>(k)].push_back(q);
    }
  // Each derivative curve (degree q = p - k, the same knots) by de Boor's triangle.
  std::array<LongVec, 4> h{};
  for (int k = 0; k <= std::min(3, p); ++k) {
    std::vector<LongVec> d = a[static_cast<std::size_t>(k)];
    const int q = p - k;
    for (int r = 1; r <= q; ++r)
      for (int m = q; m >= r; --m) {
        const int i = s - q + m;
        const long double alpha = (x - U(i)) / (U(i + q + 1 - r) - U(i));
        for (std::size_t n = 0; n < 4; ++n)
          d[static_cast<std::size_t>(m)][n] =
              (1 - alpha) * d[static_cast<std::size_t>(m - 1)][n] + alpha * d[static_cast<std::size_t>(m)][n];
      }
    h[static_cast<std::size_t>(k)] = d[static_cast<std::size_t>(q)];
  }
  // C^(k) = (A^(k) - sum_i binom(k, i) w^(i) C^(k-i)) / w.
  static constexpr long double binom[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};
  std::array<std::array<long double, 3>, 4> out{};
  for (std::size_t k = 0; k < 4; ++k)
    for (std::size_t m = 0; m < 3; ++m) {
      long double v = h[k][m];
      for (std::size_t i = 1; i <= k; ++i) v -= binom[k][i] * h[i][3] * out[k - i][m];
      out[k][m] = v / h[0][3];
    }
  return out;
}

// |a - b| for a double and a long double vector, computed in long double.
double distance(const Vec3& a, const std::array<long double, 3>& b) {
  long double s = 0;
  for (std::size_t m = 0; m < 3; ++m) {
    const long double d = static_cast<long double>(a[m]) - b[m];
    s += d * d;
  }
  return static_cast<double>(std::sqrt(s));
}

// The worst of one kind of error, and where it was.
struct Worst {
  double value = 0;
  double t = 0;
  std::size_t edge = 0;
  void update(double e, double at, std::size_t in_edge) {
    if (e > value) value = e, t = at, edge = in_edge;
  }
};

struct FileReport {
  std::size_t edges = 0, bspline_edges = 0, curves = 0, rational = 0, periodic = 0, samples = 0;
  std::map<int, std::size_t> degrees;
  std::array<Worst, 4> castel_occt, castel_exact, occt_exact;
  std::size_t occt_overruled = 0;  // samples where castel and OCCT differ by more than the limit
  std::array<Worst, 4> unexplained;  // ... and castel is not the closer one to the reference
  // D1..D3 relative to S alone (the derivatives do not depend on where the curve lies).
  std::array<Worst, 4> castel_invariant;
};

// Compares one curve with castel's conversion of it; errors go to the report and to
// BOOST_TEST with the edge and parameter at fault.
void check_curve(const Handle(Geom_BSplineCurve)& g, std::size_t edge, FileReport& report) {
  const BSpline<3> c = occt::from_occt(g);  // a castel::Error goes to check_file
  const int p = c.degree();
  ++report.curves;
  ++report.degrees[p];
  report.rational += c.is_rational();
  report.periodic += c.is_periodic();

  // castel's curve holds OCCT's poles and weights bit for bit (periodic: unwrapped).
  std::string pole_difference;
  for (std::size_t i = 0; i < c.poles().size() && pole_difference.empty(); ++i) {
    const int o = static_cast<int>(i % static_cast<std::size_t>(g->NbPoles())) + 1;
    const gp_Pnt& q = g->Pole(o);
    if (!test::same_bits(c.poles()[i][0], q.X()) || !test::same_bits(c.poles()[i][1], q.Y()) ||
        !test::same_bits(c.poles()[i][2], q.Z()) ||
        (g->IsRational() && !test::same_bits(c.weights()[i], g->Weight(o))))
      pole_difference = "pole " + std::to_string(i);
  }
  BOOST_TEST(pole_difference.empty(), "edge " << edge << ": " << pole_difference << " differs from OCCT's");
  BOOST_TEST(c.is_rational() == static_cast<bool>(g->IsRational()), "edge " << edge);
  BOOST_TEST(c.is_periodic() == static_cast<bool>(g->IsPeriodic()), "edge " << edge);
  BOOST_TEST(c.domain().first == g->FirstParameter(), "edge " << edge);
  BOOST_TEST(c.domain().last == g->LastParameter(), "edge " << edge);

  const std::string round_trip = test::bit_difference(c, occt::from_occt(occt::to_occt(c)));
  BOOST_TEST(round_trip.empty(), "edge " << edge << ": from_occt(to_occt(c)) changed " << round_trip);

  // S: the size; S0 >= S: the size a double evaluation can resolve, since no double lies
  // closer than half an ulp of the largest coordinate (1e-12 S0 >= 9 ulps of it).
  const double diagonal = bounding_box(c).diagonal();
  const double size = diagonal > 0 ? diagonal : 1.0;  // all poles equal: absolute errors
  double largest = 0;
  for (const auto& P : c.poles()) largest = std::max(largest, max_abs(P));
  const double resolved = std::max(size, largest / 512);
  const auto& u = c.knots();
  for (int i = g->FirstUKnotIndex(); i < g->LastUKnotIndex(); ++i) {
    const double a = g->Knot(i), b = g->Knot(i + 1);
    const double h = b - a;
    for (int j = 0; j <= 16; ++j) {
      const double t = j == 16 ? b : a + h * j / 16;
      // The span [a, b] from either end: right of a inside and at a, left of b at b.
      const Side side = t == b ? Side::left : Side::right;
      const auto it = side == Side::right ? std::upper_bound(u.begin(), u.end(), t)
                                          : std::lower_bound(u.begin(), u.end(), t);
      const int s = static_cast<int>(it - u.begin()) - 1;
      if (s < p || s >= c.pole_count() || u[static_cast<std::size_t>(s)] != a ||
          u[static_cast<std::size_t>(s) + 1] != b) {
        BOOST_ERROR("edge " << edge << ": OCCT's span [" << a << ", " << b << "] is not castel's span " << s);
        return;
      }
      const auto d = c.derivatives(t, 3, Extrapolation::error, side);
      const auto o = test::occt_local_d3(g, t, i);
      const auto r = long_double_derivatives(c, t, s);
      ++report.samples;
      // h^k / (p! / (p-k)!): the k-th derivative as a length (see the top of the file).
      double scale = 1;
      for (std::size_t k = 0; k < 4; ++k) {
        if (k > 0) scale *= h / std::max(1, p - static_cast<int>(k) + 1);
        const double co = norm(d[k] - o[k]) * scale / resolved;
        const double cr = distance(d[k], r[k]) * scale / resolved;
        const double orr = distance(o[k], r[k]) * scale / resolved;
        report.castel_occt[k].update(co, t, edge);
        report.castel_exact[k].update(cr, t, edge);
        report.occt_exact[k].update(orr, t, edge);
        if (co > limit) {
          ++report.occt_overruled;
          if (!(orr > cr)) report.unexplained[k].update(co, t, edge);
        }
        if (k > 0) {
          report.castel_invariant[k].update(distance(d[k], r[k]) * scale / size, t, edge);
        }
      }
    }
  }
}

std::string lower_extension(const fs::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return e;
}

bool is_cad_file(const fs::path& path) {
  static const std::set<std::string> extensions = {".stp", ".step", ".igs", ".iges", ".brep"};
  return extensions.count(lower_extension(path)) > 0;
}

// OCCT's own readers: IGES B-splines kept whole (occt-cgal.md §1.9), default healing.
// An empty shape and a message when OCCT cannot read the file.
TopoDS_Shape read_shape(const fs::path& path, std::string& failure) {
  const std::string e = lower_extension(path), name = path.string();
  try {
    if (e == ".brep") {
      TopoDS_Shape shape;
      BRep_Builder builder;
      if (!BRepTools::Read(shape, name.c_str(), builder)) failure = "BRepTools::Read failed";
      return shape;
    }
    const auto transfer = [&](XSControl_Reader& reader) {
      if (reader.ReadFile(name.c_str()) != IFSelect_RetDone) {
        failure = "ReadFile failed";
        return TopoDS_Shape();
      }
      if (reader.TransferRoots() == 0) failure = "TransferRoots transferred nothing";
      return reader.OneShape();
    };
    if (e == ".igs" || e == ".iges") {
      IGESControl_Reader reader;  // its constructor sets the IGES statics up; then ours
      Interface_Static::SetIVal("read.iges.bspline.continuity", 0);
      return transfer(reader);
    }
    STEPControl_Reader reader;
    return transfer(reader);
  } catch (const Standard_Failure& f) {
    failure = std::string("OCCT threw ") + f.DynamicType()->Name() + ": " + f.GetMessageString();
  }
  return TopoDS_Shape();
}

std::string format_worst(const std::array<Worst, 4>& w) {
  std::ostringstream out;
  out.precision(2);
  for (std::size_t k = 0; k < 4; ++k) out << (k ? " " : "") << w[k].value;
  return out.str();
}

// The limits every report must keep: castel within 1e-12 of the exact value (relative to S0,
// and for D1..D3 to S alone), and where castel and OCCT differ by more, OCCT the further off.
void check_report(const FileReport& report) {
  for (std::size_t k = 0; k < 4; ++k) {
    const Worst& w = report.castel_exact[k];
    BOOST_TEST(w.value <= limit, "D" << k << " of castel is " << w.value << " of the size from the exact value at t = "
                                     << w.t << " on edge " << w.edge);
    const Worst& x = report.unexplained[k];
    BOOST_TEST(x.value == 0.0, "D" << k << " of castel and OCCT differ by " << x.value << " of the size at t = "
                                   << x.t << " on edge " << x.edge << ", and OCCT is not the further from exact");
    if (k == 0) continue;
    const Worst& v = report.castel_invariant[k];
    BOOST_TEST(v.value <= limit, "D" << k << " of castel is " << v.value << " of S (not S0) from the exact value at t = "
                                     << v.t << " on edge " << v.edge);
  }
}

// Reads one file, checks every B-spline edge and prints what it found.
void check_file(const fs::path& path) {
  BOOST_TEST_CONTEXT(path.string()) {
    const auto start = std::chrono::steady_clock::now();
    std::string failure;
    const TopoDS_Shape shape = read_shape(path, failure);
    BOOST_TEST(failure.empty(), "OCCT could not read it: " << failure);
    BOOST_TEST(!shape.IsNull(), "OCCT read no shape");
    if (shape.IsNull()) return;
    const auto read = std::chrono::steady_clock::now();

    TopTools_IndexedMapOfShape edges;
    TopExp::MapShapes(shape, TopAbs_EDGE, edges);
    FileReport report;
    report.edges = static_cast<std::size_t>(edges.Extent());
    // Edges sharing one curve are checked once; the handles stay alive so that no address
    // is reused by a later located copy.
    std::vector<Handle(Geom_BSplineCurve)> kept;
    std::set<const Geom_BSplineCurve*> seen;
    for (int e = 1; e <= edges.Extent(); ++e) {
      Standard_Real first = 0, last = 0;
      Handle(Geom_Curve) curve = BRep_Tool::Curve(TopoDS::Edge(edges(e)), first, last);
      while (!curve.IsNull() && curve->IsKind(STANDARD_TYPE(Geom_TrimmedCurve)))
        curve = Handle(Geom_TrimmedCurve)::DownCast(curve)->BasisCurve();
      const Handle(Geom_BSplineCurve) g = Handle(Geom_BSplineCurve)::DownCast(curve);
      if (g.IsNull()) continue;
      ++report.bspline_edges;
      if (!seen.insert(g.get()).second) continue;
      kept.push_back(g);
      try {
        check_curve(g, static_cast<std::size_t>(e), report);
      } catch (const Error& error) {
        BOOST_ERROR("edge " << e << ": castel refused the curve: " << error.what());
      }
    }
    const auto done = std::chrono::steady_clock::now();

    std::ostringstream degrees;
    for (const auto& [p, n] : report.degrees) degrees << (degrees.tellp() > 0 ? " " : "") << p << ":" << n;
    const auto ms = [](auto d) { return std::chrono::duration_cast<std::chrono::milliseconds>(d).count(); };
    BOOST_TEST_MESSAGE(path.filename().string()
                       << ": " << report.edges << " edges, " << report.bspline_edges << " B-spline edges ("
                       << report.curves << " curves, " << report.rational << " rational, " << report.periodic
                       << " periodic), degrees {" << degrees.str() << "}, " << report.samples
                       << " samples; worst error / size D0..D3: castel-OCCT " << format_worst(report.castel_occt)
                       << ", castel-exact " << format_worst(report.castel_exact) << ", OCCT-exact "
                       << format_worst(report.occt_exact) << "; translation-invariant D1..D3: castel "
                       << format_worst(report.castel_invariant) << "; OCCT overruled at " << report.occt_overruled
                       << " (sample, order) pairs; read " << ms(read - start) << " ms, checked "
                       << ms(done - read) << " ms");
    check_report(report);
  }
}

std::vector<fs::path> cad_files(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file() && is_cad_file(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

BOOST_AUTO_TEST_CASE(reference_is_exact_on_known_curves) {
  // The long-double reference itself. On the rational quarter circle of radius 2 (The
  // NURBS Book ex. 7.1, weights 1, sqrt(2)/2, 1) C(1/2) = (sqrt 2, sqrt 2, 0), and |C| = 2
  // for every parametrisation gives C.C' = 0, C.C'' + C'.C' = 0, C.C''' + 3 C'.C'' = 0.
  const double r = std::sqrt(0.5);
  const BSpline<3> quarter(2, {0, 0, 0, 1, 1, 1}, {{{2, 0, 0}}, {{2, 2, 0}}, {{0, 2, 0}}}, {1, r, 1});
  const auto dot = [](const std::array<long double, 3>& x, const std::array<long double, 3>& y) {
    return static_cast<double>(x[0] * y[0] + x[1] * y[1] + x[2] * y[2]);
  };
  for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    const auto d = long_double_derivatives(quarter, t, 2);
    BOOST_TEST(std::fabs(dot(d[0], d[0]) - 4) <= 1e-15, "t " << t);
    BOOST_TEST(std::fabs(dot(d[0], d[1])) <= 1e-15 * dot(d[1], d[1]), "t " << t);
    BOOST_TEST(std::fabs(dot(d[0], d[2]) + dot(d[1], d[1])) <= 1e-15 * dot(d[1], d[1]), "t " << t);
    BOOST_TEST(std::fabs(dot(d[0], d[3]) + 3 * dot(d[1], d[2])) <= 1e-15 * std::fabs(dot(d[0], d[3])), "t " << t);
  }
  const auto m = long_double_derivatives(quarter, 0.5, 2);
  BOOST_TEST(std::fabs(static_cast<double>(m[0][0]) - std::sqrt(2.0)) <= 1e-15);
  BOOST_TEST(std::fabs(static_cast<double>(m[0][1]) - std::sqrt(2.0)) <= 1e-15);
  // On a polynomial cubic the reference agrees with castel's basis-function sum.
  const BSpline<3> cubic(3, {0, 0, 0, 0, 0.3, 1, 1, 1, 1},
                         {{{0, 0, 0}}, {{1, 2, 0}}, {{3, 3, 1}}, {{4, 0, 2}}, {{6, 1, 0}}});
  for (double t : {0.1, 0.3, 0.7}) {
    const int s = t < 0.3 ? 3 : 4;
    const auto e = long_double_derivatives(cubic, t, s);
    const auto c = cubic.derivatives(t, 3);
    for (std::size_t k = 0; k < 4; ++k) BOOST_TEST(distance(c[k], e[k]) <= 1e-12, "t " << t << " k " << k);
  }
}

BOOST_AUTO_TEST_CASE(real_files_agree_with_geom_bspline_curve, *boost::unit_test::precondition(test::have_real_files())) {
  const fs::path folder = test::real_files_dir();
  BOOST_REQUIRE_MESSAGE(fs::is_directory(folder), "the team's real files are missing: no folder " << folder.string());
  const auto files = cad_files(folder);
  BOOST_REQUIRE_MESSAGE(!files.empty(), "no .stp/.step/.igs/.iges/.brep file in " << folder.string());
  for (const auto& f : files) check_file(f);
}

BOOST_AUTO_TEST_CASE(occt_misc_samples_agree_with_geom_bspline_curve) {
  const fs::path folder = "/usr/share/opencascade/data";
  if (!fs::is_directory(folder)) {
    BOOST_TEST_MESSAGE("occt-misc is not installed (no " << folder.string() << "): skipped");
    return;
  }
  for (const auto& f : cad_files(folder)) check_file(f);
}

// Random curves of every degree OCCT takes, 1 to 25, rational and not (test::random_bspline):
// clamped, 1..4 spans, interior knots of every multiplicity up to the degree (C0 at most:
// OCCT holds no break), poles in boxes of size 10^[-2, 3] up to twice their size from the
// origin: the same limits as the real files.
BOOST_AUTO_TEST_CASE(random_curves_of_degree_1_to_25_agree_with_geom_bspline_curve) {
  std::mt19937 rng(20261213);
  FileReport report;
  std::size_t index = 0;
  for (int p = 1; p <= 25; ++p)
    for (bool rational : {false, true}) {
      test::RandomBSpline options;
      options.rational = rational;
      options.ends = test::RandomBSpline::Ends::clamped;
      check_curve(occt::to_occt(test::random_bspline<3>(rng, p, options)), ++index, report);
    }
  BOOST_TEST_MESSAGE("random curves: " << report.curves << " curves, " << report.samples
                     << " samples; worst error / size D0..D3: castel-OCCT " << format_worst(report.castel_occt)
                     << ", castel-exact " << format_worst(report.castel_exact) << ", OCCT-exact "
                     << format_worst(report.occt_exact) << "; OCCT overruled at " << report.occt_overruled
                     << " (sample, order) pairs");
  BOOST_TEST(report.curves == 50u);
  check_report(report);
}
