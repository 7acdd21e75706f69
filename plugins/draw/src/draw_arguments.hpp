// What every castel command in DRAW does with its arguments: numbers and options read with
// their errors named, DRAW variables taken as curves or shapes, and one wrapper that turns
// castel's and OCCT's exceptions into DRAW's convention (a message and 1, never a crash).
#pragma once

#include <Draw_Interpretor.hxx>
#include <Geom_Curve.hxx>
#include <TopoDS_Shape.hxx>

#include <functional>
#include <string>

#include "castel/error.hpp"

namespace castel::draw {

/// Bad arguments: the command prints the message and its usage, and returns 1.
struct UsageError : Error {
  using Error::Error;
};

/// `text` as a finite number; throws UsageError naming `option` otherwise.
double parse_number(const char* option, const char* text);

/// `text` as a number > 0 (finite); throws UsageError naming `option` otherwise.
double parse_positive(const char* option, const char* text);

/// The DRAW variable `name` as a 3D curve (a Geom_Curve), or null when it is not one.
Handle(Geom_Curve) curve_variable(const char* name);

/// The DRAW variable `name` as a shape, or a null shape when it is not one.
TopoDS_Shape shape_variable(const char* name);

/// `text` as the command's result, without its last newline (DRAW ends each result with one).
void print(Draw_Interpretor& di, std::string text);

/// Runs `body`; castel::Error and OCCT's Standard_Failure become "command: message" on `di`
/// and 1, a UsageError adds "usage: <usage>".
int run_command(Draw_Interpretor& di, const char* command, const char* usage, const std::function<int()>& body);

}  // namespace castel::draw
