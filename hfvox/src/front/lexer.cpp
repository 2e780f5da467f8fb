#include "front/lexer.h"

#include <cctype>
#include <cstdlib>

#include "hfvox/hfvox.h"

namespace hfvox::front {

const char* token_description(Tok t) {
  switch (t) {
    case Tok::End: return "end of file";
    case Tok::Number: return "a number";
    case Tok::Ident: return "a name";
    case Tok::String: return "a string";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LBracket: return "'['";
    case Tok::RBracket: return "']'";
    case Tok::LBrace: return "'{'";
    case Tok::RBrace: return "'}'";
    case Tok::Comma: return "','";
    case Tok::Semicolon: return "';'";
    case Tok::Plus: return "'+'";
    case Tok::Minus: return "'-'";
    case Tok::Star: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::Caret: return "'^'";
    case Tok::Pipe: return "'|'";
    case Tok::Amp: return "'&'";
    case Tok::Backslash: return "'\\'";
    case Tok::At: return "'@'";
    case Tok::Tilde: return "'~'";
    case Tok::Assign: return "'='";
    case Tok::NotEqual: return "'/='";
    case Tok::Less: return "'<'";
    case Tok::Greater: return "'>'";
    case Tok::LessEq: return "'<='";
    case Tok::GreaterEq: return "'>='";
    case Tok::KwAnd: return "'and'";
    case Tok::KwOr: return "'or'";
    case Tok::KwNot: return "'not'";
    case Tok::KwArray: return "'array'";
    case Tok::KwIf: return "'if'";
    case Tok::KwThen: return "'then'";
    case Tok::KwElse: return "'else'";
    case Tok::KwEndif: return "'endif'";
    case Tok::KwWhile: return "'while'";
    case Tok::KwLoop: return "'loop'";
    case Tok::KwEndloop: return "'endloop'";
  }
  return "?";
}

namespace {

Tok keyword(const std::string& s) {
  if (s == "and") return Tok::KwAnd;
  if (s == "or") return Tok::KwOr;
  if (s == "not") return Tok::KwNot;
  if (s == "array") return Tok::KwArray;
  if (s == "if") return Tok::KwIf;
  if (s == "then") return Tok::KwThen;
  if (s == "else") return Tok::KwElse;
  if (s == "endif") return Tok::KwEndif;
  if (s == "while") return Tok::KwWhile;
  if (s == "loop") return Tok::KwLoop;
  if (s == "endloop") return Tok::KwEndloop;
  return Tok::Ident;
}

}  // namespace

std::vector<Token> tokenize(std::string_view src, const std::string& file) {
  // Tokens take ~150 bytes each, so a huge file would exhaust memory (and minutes) before the
  // parser's size limits see it: refuse it by its length first.
  if (src.size() > kMaxSourceBytes)
    throw CompileError(file, 1, 1,
                       "the file is " + std::to_string(src.size()) + " bytes, more than the " +
                           std::to_string(kMaxSourceBytes >> 20) + " MiB a model may have");
  std::vector<Token> out;
  size_t i = 0;
  int line = 1, col = 1;
  auto advance = [&](size_t k) {
    for (size_t j = 0; j < k && i < src.size(); ++j, ++i) {
      if (src[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
  };
  while (true) {
    // Skip white space and comments.
    while (i < src.size()) {
      char c = src[i];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        advance(1);
      } else if (c == '-' && i + 1 < src.size() && src[i + 1] == '-') {
        while (i < src.size() && src[i] != '\n') advance(1);
      } else {
        break;
      }
    }
    Token t;
    t.pos = {line, col};
    if (i >= src.size()) {
      t.kind = Tok::End;
      out.push_back(t);
      return out;
    }
    const unsigned char c = static_cast<unsigned char>(src[i]);
    if (std::isalpha(c)) {
      size_t j = i;
      while (j < src.size() && (std::isalnum(static_cast<unsigned char>(src[j])) || src[j] == '_')) ++j;
      t.written = std::string(src.substr(i, j - i));
      t.text = t.written;
      for (char& ch : t.text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      t.kind = keyword(t.text);
      advance(j - i);
      out.push_back(std::move(t));
      continue;
    }
    if (std::isdigit(c) || (c == '.' && i + 1 < src.size() && std::isdigit(static_cast<unsigned char>(src[i + 1])))) {
      // digits [. digits] [e [+-] digits]
      size_t j = i;
      while (j < src.size() && std::isdigit(static_cast<unsigned char>(src[j]))) ++j;
      if (j < src.size() && src[j] == '.') {
        ++j;
        while (j < src.size() && std::isdigit(static_cast<unsigned char>(src[j]))) ++j;
      }
      if (j < src.size() && (src[j] == 'e' || src[j] == 'E')) {
        size_t k = j + 1;
        if (k < src.size() && (src[k] == '+' || src[k] == '-')) ++k;
        if (k >= src.size() || !std::isdigit(static_cast<unsigned char>(src[k])))
          throw CompileError(file, line, col, "malformed number: exponent without digits");
        while (k < src.size() && std::isdigit(static_cast<unsigned char>(src[k]))) ++k;
        j = k;
      }
      if (j < src.size() && (std::isalpha(static_cast<unsigned char>(src[j])) || src[j] == '_'))
        throw CompileError(file, line, col,
                           "malformed number '" + std::string(src.substr(i, j + 1 - i)) + "'");
      t.text = std::string(src.substr(i, j - i));
      t.number = std::strtod(t.text.c_str(), nullptr);
      t.kind = Tok::Number;
      advance(j - i);
      out.push_back(std::move(t));
      continue;
    }
    auto two = [&](char next) { return i + 1 < src.size() && src[i + 1] == next; };
    size_t len = 1;
    switch (c) {
      case '(': t.kind = Tok::LParen; break;
      case ')': t.kind = Tok::RParen; break;
      case '[': t.kind = Tok::LBracket; break;
      case ']': t.kind = Tok::RBracket; break;
      case '{': t.kind = Tok::LBrace; break;
      case '}': t.kind = Tok::RBrace; break;
      case ',': t.kind = Tok::Comma; break;
      case ';': t.kind = Tok::Semicolon; break;
      case '+': t.kind = Tok::Plus; break;
      case '-': t.kind = Tok::Minus; break;
      case '*': t.kind = Tok::Star; break;
      case '^': t.kind = Tok::Caret; break;
      case '|': t.kind = Tok::Pipe; break;
      case '&': t.kind = Tok::Amp; break;
      case '\\': t.kind = Tok::Backslash; break;
      case '@': t.kind = Tok::At; break;
      case '~': t.kind = Tok::Tilde; break;
      case '=': t.kind = Tok::Assign; break;
      case '/':
        if (two('=')) { t.kind = Tok::NotEqual; len = 2; } else { t.kind = Tok::Slash; }
        break;
      case '<':
        if (two('=')) { t.kind = Tok::LessEq; len = 2; } else { t.kind = Tok::Less; }
        break;
      case '>':
        if (two('=')) { t.kind = Tok::GreaterEq; len = 2; } else { t.kind = Tok::Greater; }
        break;
      case '"': {
        size_t j = i + 1;
        while (j < src.size() && src[j] != '"' && src[j] != '\n') ++j;
        if (j >= src.size() || src[j] != '"')
          throw CompileError(file, line, col, "unterminated string: expected a closing '\"' on the same line");
        t.kind = Tok::String;
        t.text = std::string(src.substr(i + 1, j - i - 1));
        len = j + 1 - i;
        break;
      }
      default: {
        std::string shown;
        if (c >= 0x20 && c < 0x7f) {
          shown = std::string("'") + static_cast<char>(c) + "'";
        } else {
          static const char* hex = "0123456789abcdef";
          shown = std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
        }
        throw CompileError(file, line, col, "unexpected character " + shown);
      }
    }
    if (t.text.empty()) t.text = std::string(src.substr(i, len));
    advance(len);
    out.push_back(std::move(t));
  }
}

}  // namespace hfvox::front
