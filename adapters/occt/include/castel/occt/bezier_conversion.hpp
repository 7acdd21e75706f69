// Bézier curves between castel and OpenCASCADE (Geom_BezierCurve, Geom2d_BezierCurve).
//
// The conversion is exact: poles and weights are copied bit for bit, both ways. A
// polynomial castel curve becomes a non-rational OCCT curve (no weights array) and a
// non-rational OCCT curve comes back with empty weights; a rational curve stays rational.
//
// One case OCCT cannot represent: a rational castel curve whose weights are all equal
// (within gp::Resolution()). Geom_BezierCurve then drops the weights and stores a
// polynomial curve, which is the same curve geometrically (equal weights cancel), so
// from_occt(to_occt(c)) has the poles of c and empty weights.
//
// OCCT's maximum degree is 25 (Geom_BezierCurve::MaxDegree()); to_occt of a higher degree
// throws castel::Error. Every failure is a castel::Error: OCCT exceptions
// (Standard_Failure) are caught and rethrown with OCCT's message, null handles are refused.
#pragma once

#include <Geom2d_BezierCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <Standard_Handle.hxx>

#include "castel/bezier.hpp"

namespace castel::occt {

/// The highest degree OCCT accepts for a Bézier curve (Geom_BezierCurve::MaxDegree()).
inline constexpr int max_bezier_degree = 25;

Handle(Geom_BezierCurve) to_occt(const Bezier<3>& curve);
Handle(Geom2d_BezierCurve) to_occt(const Bezier<2>& curve);

Bezier<3> from_occt(const Handle(Geom_BezierCurve)& curve);
Bezier<2> from_occt(const Handle(Geom2d_BezierCurve)& curve);

}  // namespace castel::occt
