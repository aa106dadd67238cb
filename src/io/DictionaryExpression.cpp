#include "io/DictionaryExpression.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <vector>

#include "io/Dictionary.hpp"
#include "io/DictionaryTokenizer.hpp"

namespace pfem::dictionary_detail {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isNameChar(char c) { return isNameStart(c) || isDigit(c); }

// A function of the expression language: its name, how many arguments it takes (at
// least, and at most; -1 for any number) and what it computes.
struct Function {
  const char* name;
  int minArguments, maxArguments;
  double (*apply)(const std::vector<double>&);
};

const std::vector<Function>& functions() {
  using Args = const std::vector<double>&;
  constexpr double degree = std::numbers::pi / 180.0;
  static const std::vector<Function> table{
      {"sin", 1, 1, [](Args a) { return std::sin(a[0]); }},
      {"cos", 1, 1, [](Args a) { return std::cos(a[0]); }},
      {"tan", 1, 1, [](Args a) { return std::tan(a[0]); }},
      {"asin", 1, 1, [](Args a) { return std::asin(a[0]); }},
      {"acos", 1, 1, [](Args a) { return std::acos(a[0]); }},
      {"atan", 1, 1, [](Args a) { return std::atan(a[0]); }},
      {"atan2", 2, 2, [](Args a) { return std::atan2(a[0], a[1]); }},
      {"sinh", 1, 1, [](Args a) { return std::sinh(a[0]); }},
      {"cosh", 1, 1, [](Args a) { return std::cosh(a[0]); }},
      {"tanh", 1, 1, [](Args a) { return std::tanh(a[0]); }},
      {"sqrt", 1, 1, [](Args a) { return std::sqrt(a[0]); }},
      {"sqr", 1, 1, [](Args a) { return a[0] * a[0]; }},
      {"exp", 1, 1, [](Args a) { return std::exp(a[0]); }},
      {"log", 1, 1, [](Args a) { return std::log(a[0]); }},
      {"log10", 1, 1, [](Args a) { return std::log10(a[0]); }},
      {"abs", 1, 1, [](Args a) { return std::abs(a[0]); }},
      {"mag", 1, 1, [](Args a) { return std::abs(a[0]); }},
      {"floor", 1, 1, [](Args a) { return std::floor(a[0]); }},
      {"ceil", 1, 1, [](Args a) { return std::ceil(a[0]); }},
      {"round", 1, 1, [](Args a) { return std::round(a[0]); }},
      {"pow", 2, 2, [](Args a) { return std::pow(a[0], a[1]); }},
      {"hypot", 2, 2, [](Args a) { return std::hypot(a[0], a[1]); }},
      {"min", 2, -1,
       [](Args a) {
         double m = a[0];
         for (double v : a) m = std::min(m, v);
         return m;
       }},
      {"max", 2, -1,
       [](Args a) {
         double m = a[0];
         for (double v : a) m = std::max(m, v);
         return m;
       }},
      // OpenFOAM's degToRad() and radToDeg() without an argument are the factors.
      {"degToRad", 0, 1, [](Args a) { return a.empty() ? degree : a[0] * degree; }},
      {"radToDeg", 0, 1, [](Args a) { return a.empty() ? 1.0 / degree : a[0] / degree; }},
      {"pi", 0, 0, [](Args) { return std::numbers::pi; }},
  };
  return table;
}

std::vector<std::string> functionNames() {
  std::vector<std::string> names;
  for (const Function& f : functions()) names.emplace_back(f.name);
  return names;
}

// Recursive descent over the grammar
//
//   sum     = product { ('+' | '-') product }
//   product = signed { ('*' | '/') signed }
//   signed  = ('-' | '+') signed | power
//   power   = primary [ '^' signed ]          (right-associative: 2^3^2 = 2^9)
//   primary = number | macro | name '(' [ sum { ',' sum } ] ')' | '(' sum ')'
//
// Each level's value is checked to be finite, so an error names the operation that made
// the first non-finite number.
class Parser {
 public:
  Parser(std::string_view text, const SourceLocation& start, const MacroValue& macro)
      : text_(text), where_(start), macro_(macro) {}

  double parse() {
    skipSpace();
    if (atEnd()) fail(where_, "an empty expression: expected a number, a $macro or a function");
    const double value = sum();
    skipSpace();
    if (!atEnd())
      fail(where_, "unexpected " + describeHere() +
                       " after a complete expression (expected an "
                       "operator + - * / ^, or the end of the expression)");
    return value;
  }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  SourceLocation where_;  // of text_[position_]
  const MacroValue& macro_;
  int depth_ = 0;  // parentheses, calls and signs open: the recursion's depth

  [[noreturn]] static void fail(const SourceLocation& where, const std::string& message) {
    throw ExpressionError{where, message};
  }

  bool atEnd() const { return position_ >= text_.size(); }
  char at(std::size_t offset = 0) const {
    return position_ + offset < text_.size() ? text_[position_ + offset] : '\0';
  }
  void advance() {
    if (text_[position_] == '\n') {
      ++where_.line;
      where_.column = 1;
    } else {
      ++where_.column;
    }
    ++position_;
  }
  void skipSpace() {
    while (!atEnd() && (at() == ' ' || at() == '\t' || at() == '\n' || at() == '\r')) advance();
  }
  std::string describeHere() const {
    if (atEnd()) return "end of the expression";
    const auto code = static_cast<unsigned char>(at());
    if (code < 0x20 || code >= 0x7f) return "character (code " + std::to_string(code) + ")";
    return "'" + std::string(1, at()) + "'";
  }

  void enter(const SourceLocation& where) {
    if (++depth_ > DictionaryLimits::nestingDepth)
      fail(where, "the expression nests more than " +
                      std::to_string(DictionaryLimits::nestingDepth) +
                      " levels deep (parentheses, calls and signs), the reader's limit");
  }
  void leave() { --depth_; }

  static double finite(double value, const SourceLocation& where, const std::string& what) {
    if (!std::isfinite(value))
      fail(where, what + " is not a finite number (" +
                      (std::isnan(value) ? std::string("not a number") : std::string("infinite")) +
                      ")");
    return value;
  }

  double sum() {
    double value = product();
    while (true) {
      skipSpace();
      const char op = at();
      if (op != '+' && op != '-') return value;
      const SourceLocation where = where_;
      advance();
      const double right = product();
      value = finite(op == '+' ? value + right : value - right, where,
                     std::string("the ") + (op == '+' ? "sum" : "difference"));
    }
  }

  double product() {
    double value = signedTerm();
    while (true) {
      skipSpace();
      const char op = at();
      if (op != '*' && op != '/') return value;
      const SourceLocation where = where_;
      advance();
      const SourceLocation rightStarts = (skipSpace(), where_);
      const double right = signedTerm();
      if (op == '/' && right == 0.0)
        fail(rightStarts, "division by zero: the divisor starting here is 0");
      value = finite(op == '*' ? value * right : value / right, where,
                     std::string("the ") + (op == '*' ? "product" : "quotient"));
    }
  }

  double signedTerm() {
    skipSpace();
    if (at() == '-' || at() == '+') {
      const bool negative = at() == '-';
      enter(where_);
      advance();
      const double value = signedTerm();
      leave();
      return negative ? -value : value;
    }
    return power();
  }

  double power() {
    const double base = primary();
    skipSpace();
    if (at() != '^') return base;
    const SourceLocation where = where_;
    advance();
    enter(where);
    const double exponent = signedTerm();
    leave();
    return finite(std::pow(base, exponent), where,
                  "the power " + formatNumber(base) + "^" + formatNumber(exponent));
  }

  double primary() {
    skipSpace();
    const SourceLocation start = where_;
    const char c = at();
    if (isDigit(c) || (c == '.' && isDigit(at(1)))) return number();
    if (c == '$') return macroValue();
    if (c == '(') {
      enter(start);
      advance();
      const double value = sum();
      skipSpace();
      if (at() != ')')
        fail(where_, "expected ')' to close the '(' at line " + std::to_string(start.line) +
                         ", column " + std::to_string(start.column) + ", found " + describeHere());
      advance();
      leave();
      return value;
    }
    if (isNameStart(c)) return call();
    fail(start, "expected a number, a $macro, a function such as sin(...) or '(', found " +
                    describeHere());
  }

  double number() {
    const SourceLocation start = where_;
    const std::size_t first = position_;
    while (isDigit(at())) advance();
    if (at() == '.') {
      advance();
      while (isDigit(at())) advance();
    }
    // An exponent only when digits follow, so that `2e` is reported as what it is.
    if ((at() == 'e' || at() == 'E') &&
        (isDigit(at(1)) || ((at(1) == '+' || at(1) == '-') && isDigit(at(2))))) {
      advance();
      if (at() == '+' || at() == '-') advance();
      while (isDigit(at())) advance();
    }
    if (isNameChar(at()) || at() == '.') {
      while (isNameChar(at()) || at() == '.') advance();
      fail(start, "bad number '" + std::string(text_.substr(first, position_ - first)) +
                      "': expected a number such as 2, 0.5 or 1e-3");
    }
    const std::string written(text_.substr(first, position_ - first));
    double value = 0.0;
    if (!parseNumber(written, value))
      fail(start, "bad number '" + written + "': expected a number such as 2, 0.5 or 1e-3");
    return value;
  }

  double macroValue() {
    const SourceLocation start = where_;
    advance();  // '$'
    std::string name;
    if (at() == '{') {
      advance();
      while (!atEnd() && at() != '}') {
        name += at();
        advance();
      }
      if (at() != '}') fail(start, "unterminated macro: '${' opened here has no closing '}'");
      advance();
    } else {
      // Scoped names as elsewhere: $a, $sub/key, $../key, $/key. A '/' belongs to the name
      // only before a name or '.', so that $length/2 divides; $a/b is the key b of a, as
      // everywhere in a dictionary (write $a / b or ${a}/b to divide).
      while (true) {
        const char c = at();
        const bool take = isNameChar(c) || (c == '/' && (isNameStart(at(1)) || at(1) == '.')) ||
                          (c == '.' && (name.empty() || name.back() == '/' || name.back() == '.'));
        if (!take) break;
        name += c;
        advance();
      }
    }
    if (name.empty()) fail(start, "expected a name after '$' (e.g. $theta or ${sub/key})");
    return finite(macro_(name, start), start, "the macro '$" + name + "'");
  }

  double call() {
    const SourceLocation start = where_;
    std::string name;
    while (isNameChar(at())) {
      name += at();
      advance();
    }
    const Function* function = nullptr;
    for (const Function& f : functions())
      if (name == f.name) function = &f;
    if (!function) {
      const std::string near = nearestKey(name, functionNames());
      fail(start, "unknown function or name '" + name + "'" +
                      (near.empty() ? std::string() : "; did you mean '" + near + "'?") +
                      " (the functions: " + joined(functionNames()) + ")");
    }
    skipSpace();
    if (at() != '(')
      fail(where_, "expected '(' after the function '" + name + "', found " + describeHere() +
                       (name == "pi" ? std::string(" (write pi())") : std::string()));
    enter(where_);
    advance();
    std::vector<double> arguments;
    skipSpace();
    if (at() != ')') {
      while (true) {
        arguments.push_back(sum());
        skipSpace();
        if (at() == ',') {
          advance();
          continue;
        }
        if (at() == ')') break;
        fail(where_,
             "expected ',' or ')' in the arguments of '" + name + "', found " + describeHere());
      }
    }
    advance();  // ')'
    leave();
    const int count = static_cast<int>(arguments.size());
    if (count < function->minArguments ||
        (function->maxArguments >= 0 && count > function->maxArguments)) {
      std::string expected = function->maxArguments < 0
                                 ? "at least " + std::to_string(function->minArguments)
                                 : (function->minArguments == function->maxArguments
                                        ? std::to_string(function->minArguments)
                                        : std::to_string(function->minArguments) + " or " +
                                              std::to_string(function->maxArguments));
      fail(start, "the function '" + name + "' takes " + expected + " argument" +
                      (expected == "1" ? "" : "s") + ", found " + std::to_string(count));
    }
    std::string shown = name + "(";
    for (std::size_t k = 0; k < arguments.size(); ++k)
      shown += (k ? ", " : "") + formatNumber(arguments[k]);
    return finite(function->apply(arguments), start, shown + ")");
  }
};

}  // namespace

double evaluateExpression(std::string_view text, const SourceLocation& start,
                          const MacroValue& macro) {
  return Parser(text, start, macro).parse();
}

std::string formatNumber(double value) {
  char buffer[64];
  const auto [end, errc] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (errc != std::errc()) return "?";
  return std::string(buffer, end);
}

}  // namespace pfem::dictionary_detail
