#pragma once
// The arithmetic of OpenFOAM's `#eval` directive, for dictionaries whose geometry follows
// from a few entries (an angle, a length):
//
//     theta   55;
//     wallTop (#eval{ 2.3 * cos(degToRad($theta)) } #eval "0.3 * sin(degToRad($theta))");
//
// An expression gives one scalar. It has numbers (2, -0.5, 1e-3), `$name` and `${name}`
// macros (scoped as everywhere else in the dictionary, $sub/key and $../key; they must
// name one number; `$length/2` divides, `$a/b` is the key b of a, `${a}/b` divides),
// + - * / and ^ (power, right-associative and binding tighter than unary minus, as in
// mathematics: -2^2 = -4), parentheses, and the functions
//
//     sin cos tan asin acos atan atan2(y, x) sinh cosh tanh sqrt sqr exp log log10
//     abs mag floor ceil round pow(x, y) hypot(x, y) min(a, b, ...) max(a, b, ...)
//     degToRad(deg) radToDeg(rad) pi()   (degToRad() and radToDeg() alone: the factors)
//
// with the names and meanings of OpenFOAM.com's #eval (its expressions library), which
// also writes pi() with parentheses. Angles are in radians, as there.
//
// A result that is not a finite number (sqrt(-1), log(0), an overflow) and a division
// by zero are errors, as is anything else that is not an expression: each names the place
// in the file, what was found and what was expected.
#include <functional>
#include <string>
#include <string_view>

#include "core/InputError.hpp"

namespace pfem::dictionary_detail {

// What went wrong and where; the dictionary parser adds the key path.
struct ExpressionError {
  SourceLocation where;
  std::string message;
};

// The value of the macro `name` (without '$'), used at `where`; throws ExpressionError or
// InputError when it is not one number.
using MacroValue = std::function<double(const std::string& name, const SourceLocation& where)>;

// Evaluates `text`, whose first character is at `start` in its file. Throws
// ExpressionError (or what `macro` throws).
double evaluateExpression(std::string_view text, const SourceLocation& start,
                          const MacroValue& macro);

// The shortest text that reads back as exactly `value` ("0.5", "1.2246467991473532e-16").
std::string formatNumber(double value);

}  // namespace pfem::dictionary_detail
