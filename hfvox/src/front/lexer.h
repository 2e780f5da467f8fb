// Splits HyperFun source text into tokens. Identifiers are folded to lower case; `--` starts a
// comment that runs to the end of the line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "front/ast.h"

namespace hfvox::front {

enum class Tok {
  End, Number, Ident, String,
  LParen, RParen, LBracket, RBracket, LBrace, RBrace, Comma, Semicolon,
  Plus, Minus, Star, Slash, Caret, Pipe, Amp, Backslash, At, Tilde,
  Assign /* = */, NotEqual /* /= */, Less, Greater, LessEq, GreaterEq,
  // keywords
  KwAnd, KwOr, KwNot, KwArray, KwIf, KwThen, KwElse, KwEndif, KwWhile, KwLoop, KwEndloop,
};

struct Token {
  Tok kind = Tok::End;
  SourcePos pos;
  std::string text;     // identifier (lower case) or the token as written
  std::string written;  // identifier as written
  double number = 0;
};

const char* token_description(Tok t);  // for "expected ..." messages

// Longest source accepted (32 MiB: a mesh of a million vertices written out in full).
inline constexpr std::size_t kMaxSourceBytes = std::size_t(32) << 20;

// Throws CompileError on a character that starts no token, a malformed number, or a source
// longer than kMaxSourceBytes.
std::vector<Token> tokenize(std::string_view source, const std::string& file_name);

}  // namespace hfvox::front
