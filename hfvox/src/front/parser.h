// Recursive-descent parser for the HyperFun language, following the original interpreter's
// grammar and precedence:
//
//   condition := compare {("and" | "or") compare}          -- one level, left to right
//   compare   := negation {("<" | ">" | "<=" | ">=" | "=" | "/=") negation}
//   negation  := "not" negation | expr
//   expr      := term {("+" | "-" | "|" | "&" | "\" | "@") term}   -- set operations bind
//   term      := power {("*" | "/") power}                          -- like + and -
//   power     := unary {"^" unary}                                  -- left to right
//   unary     := ("-" | "+" | "~") unary | primary                  -- so -2^2 = 4
//
// Relations and logic appear only in the conditions of `if` and `while` (where a parenthesis
// may hold a whole condition); everywhere else an expression is arithmetic.
#pragma once

#include <string>
#include <string_view>

#include "front/ast.h"

namespace hfvox::front {

// Throws CompileError ("file:line:column: error: expected ...") on the first syntax error.
Program parse(std::string_view source, const std::string& file_name);

}  // namespace hfvox::front
