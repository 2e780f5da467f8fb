// compare_with_original HFVOX MODEL.hf OBJECT POINTS EXPECTED
//
// Runs `hfvox eval MODEL.hf [--object OBJECT]` on the points and compares every value it prints
// with the value the original HyperFun interpreter printed for the same point (EXPECTED, one
// line per point: f s[1] ... s[k], or "error: MESSAGE"). OBJECT "-" means the default object.
//
// Agreement: |hfvox - original| <= 1e-9 * max(|original|, 1). The floor 1 is the scale of the
// models' terms (coordinates |x| <= 3, parameters of order 1, products of a few of them), so for
// a value near 0 the bound is an absolute 1e-9, some 10^6 ulps of the terms that cancelled.
// A point where the original reports an error must be an error of the matching kind in hfvox.
// Values the original printed as nan or inf (its closed forms dividing by zero) are counted and
// skipped: hfvox never prints them.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr double kRelTol = 1e-9;
constexpr double kScale = 1.0;

std::vector<std::string> data_lines(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << path << ": cannot open\n";
    std::exit(2);
  }
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    out.push_back(line);
  }
  return out;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

// The original's error message -> the hfvox error kind (hfvox/include/hfvox/error_kind.h).
std::string kind_of_original(const std::string& message) {
  static const std::array<std::array<const char*, 2>, 8> map = {{
      {"Division by zero", "division-by-zero"},
      {"Cannot compute tan", "division-by-zero"},
      {"Negative value for square root", "sqrt-domain"},
      {"Negative for log", "log-domain"},
      {"Argument must be in range", "asin-acos-domain"},
      {"Negative value for power", "pow-domain"},
      {"Zero value in negative or zero power", "pow-domain"},
      {"Array index out of range", "index-range"},
  }};
  for (const auto& m : map)
    if (message.rfind(m[0], 0) == 0) return m[1];
  return "";
}

std::string column_name(size_t j) { return j == 0 ? "f" : "s[" + std::to_string(j) + "]"; }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::cerr << "usage: compare_with_original HFVOX MODEL.hf OBJECT POINTS EXPECTED\n";
    return 2;
  }
  const std::string hfvox = argv[1], model = argv[2], object = argv[3], points = argv[4], expected = argv[5];
  const std::vector<std::string> pts = data_lines(points), want = data_lines(expected);
  if (pts.size() != want.size()) {
    std::cerr << expected << ": " << want.size() << " lines for " << pts.size() << " points in " << points << "\n";
    return 2;
  }
  std::string cmd = "'" + hfvox + "' eval '" + model + "'";
  if (object != "-") cmd += " --object " + object;
  cmd += " < '" + points + "' 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) {
    std::cerr << "cannot run: " << cmd << "\n";
    return 2;
  }
  std::vector<std::string> got;
  std::string line;
  for (int c; (c = std::fgetc(p)) != EOF;) {
    if (c == '\n') {
      got.push_back(line);
      line.clear();
    } else {
      line += static_cast<char>(c);
    }
  }
  pclose(p);
  if (got.size() != pts.size()) {
    std::cerr << model << ": hfvox printed " << got.size() << " lines for " << pts.size() << " points\n";
    return 1;
  }

  const std::string what = model + (object != "-" ? " --object " + object : "");
  int failures = 0, compared = 0, errors_matched = 0, skipped = 0;
  double max_rel = 0;
  auto fail = [&](size_t i, const std::string& msg) {
    if (++failures <= 20) std::cerr << what << ": point (" << pts[i] << "): " << msg << "\n";
  };
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto o = words(want[i]), v = words(got[i]);
    if (!o.empty() && o[0] == "error:") {
      const std::string kind = kind_of_original(want[i].substr(7));
      if (v.empty() || v[0] != "error:")
        fail(i, "the original reports '" + want[i] + "', hfvox prints '" + got[i] + "'");
      else if (got[i].find(kind) == std::string::npos || kind.empty())
        fail(i, "the original reports '" + want[i] + "' (" + kind + "), hfvox '" + got[i] + "'");
      else
        ++errors_matched;
      continue;
    }
    if (v.size() != o.size()) {
      fail(i, "the original prints " + std::to_string(o.size()) + " values, hfvox '" + got[i] + "'");
      continue;
    }
    for (size_t j = 0; j < o.size(); ++j) {
      const double a = std::strtod(o[j].c_str(), nullptr), b = std::strtod(v[j].c_str(), nullptr);
      if (!std::isfinite(a)) {
        ++skipped;
        continue;
      }
      ++compared;
      const double scale = std::max(std::fabs(a), kScale);
      const double rel = std::fabs(a - b) / scale;
      if (!(rel <= kRelTol)) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s: original %.17g, hfvox %.17g (relative error %.3g)", column_name(j).c_str(), a,
                      b, rel);
        fail(i, buf);
      } else if (rel > max_rel) {
        max_rel = rel;
      }
    }
  }
  std::printf("%s: %d values compared, max relative error %.3g, %d errors of the same kind, %d original nan/inf skipped, "
              "%d disagreements\n",
              what.c_str(), compared, max_rel, errors_matched, skipped, failures);
  return failures == 0 ? 0 : 1;
}
