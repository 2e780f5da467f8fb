// lit_check: a lit cartoon of analytic balls against its closed form (tests/povray/lit_spheres.sh).
//
//   lit_check IMAGE [options]
//     --ball cx,cy,cz,R        (repeatable) density max_b max(0, 1 - |p - c_b| / R_b), world space
//     --level T,lit,shadow     (repeatable, T increasing) a level's grey lit and shadow colours
//     --light lx,ly,lz         the direction towards the (parallel) light
//     --tones N                the lit block's tones (default 2; 1: unlit)
//     --shadows                cast_shadows on: the balls shadow each other
//     --wall Z,lit,shadow      a wall z = Z behind the balls, lit or in shadow
//     --casts                  npr_casts_shadow on: the wall is in shadow where its path to the
//                              light crosses level 1
//     --background r,g,b       (default 0,0,0.5)
//     --size S                 the orthographic camera's width and height in world units (2.4)
//     --border PX              pixels within PX of a class border may differ (default 0.5)
//     --mirror-of IMAGE2       instead: IMAGE2 is IMAGE mirrored in x (pixel c <-> W - 1 - c),
//                              except on borders
//     --require-tones          every tone of every level covers at least 10 pixels
//     --require-cast-shadow N  at least N pixels are in a cast shadow (on a ball or the wall)
//
// The camera is POV-Ray's orthographic one at z = -5 looking along +z: pixel (c, r) of a W x H
// image is the ray through its centre, x = ((c + 1/2)/W - 1/2) size, y = ((H - 1/2 - r)/H - 1/2)
// size (tracepixel.cpp's CreateCameraRay, no anti-aliasing). For each pixel the closed form is: the deepest level k whose sphere of radius
// R_b (1 - T_k) some ray meets, its first crossing P on ball b, N = (P - c_b) / |P - c_b|,
// c = N . L; in a cast shadow when c > 0 and P + s L (s > 0) meets a level-k sphere of a ball;
// tone 1 for c <= 0 or in shadow, else min(n, 1 + ceil((n - 1) c)); colour
// shadow + (tone - 1)/(n - 1) (lit - shadow). A pixel whose rendered colour differs from that by
// more than 1.5/255 fails unless the closed form changes within PX pixels of its centre.
// Exit 0 pass, 1 fail, 2 usage or unreadable image.
#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace OIIO = OIIO_NAMESPACE;

namespace {

struct Vec {
  double x, y, z;
};
Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec operator*(double s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

struct Ball {
  Vec c;
  double r;
};
struct Level {
  double t, lit, shadow;
};

struct Scene {
  std::vector<Ball> balls;
  std::vector<Level> levels;
  Vec light{0, 0, -1};
  int tones = 2;
  bool shadows = false, casts = false, wall = false;
  double wallZ = 0, wallLit = 0, wallShadow = 0;
  double background[3] = {0, 0, 0.5};
};

// What a point of the image shows: class (for borders) and colour.
struct Shown {
  int cls = 0;  // 0 background, 1 wall lit, 2 wall shadow, 100 k + tone: level k's tone
  bool castShadow = false;
  double rgb[3] = {0, 0, 0};
};

// First s >= sMin where o + s d (|d| = 1) meets the sphere (c, r), or -1.
double sphereHit(Vec o, Vec d, Vec c, double r, double sMin) {
  const Vec m = o - c;
  const double b = dot(m, d), q = dot(m, m) - r * r, disc = b * b - q;
  if (disc < 0) return -1;
  const double s0 = -b - std::sqrt(disc), s1 = -b + std::sqrt(disc);
  if (s0 >= sMin) return s0;
  if (s1 >= sMin) return s1;
  return -1;
}

// Does the path from p towards the light meet a sphere of level k (other than where it starts)?
bool pathCrossesLevel(const Scene& sc, Vec p, int k) {
  for (const Ball& b : sc.balls) {
    const double rho = b.r * (1.0 - sc.levels[k - 1].t);
    if (rho > 0 && sphereHit(p, sc.light, b.c, rho, 1e-9) > 0) return true;
  }
  return false;
}

int toneOf(const Scene& sc, double c, bool shadowed) {
  if (sc.tones <= 1) return 1;
  if (shadowed || !(c > 0)) return 1;
  return std::min(sc.tones, 1 + int(std::ceil((sc.tones - 1) * std::min(c, 1.0))));
}

Shown shownAt(const Scene& sc, double X, double Y) {
  Shown s;
  const Vec o{X, Y, -5}, d{0, 0, 1};
  for (int k = int(sc.levels.size()); k >= 1; --k) {
    double best = -1;
    const Ball* hit = nullptr;
    for (const Ball& b : sc.balls) {
      const double rho = b.r * (1.0 - sc.levels[k - 1].t);
      const double t = rho > 0 ? sphereHit(o, d, b.c, rho, 0) : -1;
      if (t > 0 && (best < 0 || t < best)) best = t, hit = &b;
    }
    if (!hit) continue;
    const Level& lv = sc.levels[k - 1];
    const Vec p = o + best * d;
    const Vec n = (1.0 / (hit->r * (1.0 - lv.t))) * (p - hit->c);
    const double c = dot(n, sc.light);
    const bool shadowed = sc.shadows && c > 0 && pathCrossesLevel(sc, p, k);
    const int tone = toneOf(sc, c, shadowed);
    const double w = sc.tones <= 1 ? 1.0 : double(tone - 1) / double(sc.tones - 1);
    const double v = lv.shadow + w * (lv.lit - lv.shadow);
    s.cls = 100 * k + tone;
    s.castShadow = shadowed;
    s.rgb[0] = s.rgb[1] = s.rgb[2] = v;
    return s;
  }
  if (sc.wall) {
    const bool shadowed = sc.casts && pathCrossesLevel(sc, Vec{X, Y, sc.wallZ}, 1);
    s.cls = shadowed ? 2 : 1;
    s.castShadow = shadowed;
    s.rgb[0] = s.rgb[1] = s.rgb[2] = shadowed ? sc.wallShadow : sc.wallLit;
    return s;
  }
  std::copy(sc.background, sc.background + 3, s.rgb);
  return s;
}

bool readImage(const char* name, OIIO::ImageBuf& img) {
  img = OIIO::ImageBuf(name);
  if (!img.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    std::fprintf(stderr, "lit_check: cannot read %s: %s\n", name, img.geterror().c_str());
    return false;
  }
  return true;
}

bool parseList(const char* text, double* out, int n) {
  char* end = nullptr;
  for (int i = 0; i < n; ++i) {
    out[i] = std::strtod(text, &end);
    if (end == text) return false;
    text = end;
    if (i + 1 < n) {
      if (*text != ',') return false;
      ++text;
    }
  }
  return *text == '\0';
}

int usage() {
  std::fprintf(stderr, "usage: lit_check IMAGE [--ball cx,cy,cz,R]... [--level T,lit,shadow]... [--light lx,ly,lz] "
                       "[--tones N] [--shadows] [--wall Z,lit,shadow] [--casts] [--background r,g,b] [--size S] "
                       "[--border PX] [--mirror-of IMAGE2] [--require-tones] [--require-cast-shadow N]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  Scene sc;
  double size = 2.4, borderPx = 0.5;
  const char* mirrorOf = nullptr;
  bool requireTones = false;
  long requireCast = 0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool flag = a == "--shadows" || a == "--casts" || a == "--require-tones";
    if (!flag && i + 1 >= argc) return usage();
    double v[4];
    if (a == "--shadows") sc.shadows = true;
    else if (a == "--casts") sc.casts = true;
    else if (a == "--require-tones") requireTones = true;
    else if (a == "--ball" && parseList(argv[++i], v, 4)) sc.balls.push_back(Ball{{v[0], v[1], v[2]}, v[3]});
    else if (a == "--level" && parseList(argv[++i], v, 3)) sc.levels.push_back(Level{v[0], v[1], v[2]});
    else if (a == "--light" && parseList(argv[++i], v, 3)) {
      const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      sc.light = Vec{v[0] / l, v[1] / l, v[2] / l};
    } else if (a == "--tones") sc.tones = std::atoi(argv[++i]);
    else if (a == "--wall" && parseList(argv[++i], v, 3)) sc.wall = true, sc.wallZ = v[0], sc.wallLit = v[1], sc.wallShadow = v[2];
    else if (a == "--background" && parseList(argv[++i], v, 3)) std::copy(v, v + 3, sc.background);
    else if (a == "--size") size = std::atof(argv[++i]);
    else if (a == "--border") borderPx = std::atof(argv[++i]);
    else if (a == "--mirror-of") mirrorOf = argv[++i];
    else if (a == "--require-cast-shadow") requireCast = std::atol(argv[++i]);
    else return usage();
  }
  if (sc.balls.empty() || sc.levels.empty()) return usage();

  OIIO::ImageBuf img, other;
  if (!readImage(argv[1], img) || (mirrorOf && !readImage(mirrorOf, other))) return 2;
  const int W = img.spec().width, H = img.spec().height;
  if (mirrorOf && (other.spec().width != W || other.spec().height != H)) {
    std::fprintf(stderr, "lit_check: %s and %s differ in size\n", argv[1], mirrorOf);
    return 2;
  }
  auto worldX = [&](double c) { return ((c + 0.5) / W - 0.5) * size; };
  auto worldY = [&](double r) { return ((H - 0.5 - r) / H - 0.5) * size; };
  const double pixel = size / W;

  long bad = 0, borderDiffer = 0, border = 0, cast = 0;
  std::map<int, long> classes;
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) {
      const double X = worldX(c), Y = worldY(r);
      const Shown s = shownAt(sc, X, Y);
      classes[s.cls]++;
      cast += s.castShadow;
      bool onBorder = false;
      for (int a = 0; a < 16 && !onBorder; ++a) {
        const double ang = 2 * M_PI * a / 16;
        onBorder = shownAt(sc, X + borderPx * pixel * std::cos(ang), Y + borderPx * pixel * std::sin(ang)).cls != s.cls;
      }
      border += onBorder;
      float px[3], want[3];
      img.getpixel(c, r, px, 3);
      if (mirrorOf) {
        other.getpixel(W - 1 - c, r, want, 3);
      } else {
        for (int k = 0; k < 3; ++k) want[k] = float(s.rgb[k]);
      }
      bool differs = false;
      for (int k = 0; k < 3; ++k) differs = differs || std::fabs(px[k] - want[k]) > 1.5f / 255.0f;
      if (!differs) continue;
      if (onBorder) {
        ++borderDiffer;
      } else if (++bad <= 10) {
        std::printf("pixel (%d, %d): %.3f %.3f %.3f, expected %.3f %.3f %.3f (class %d)\n", c, r, px[0], px[1], px[2],
                    want[0], want[1], want[2], s.cls);
      }
    }
  std::printf("%dx%d: %ld pixels on a border (within %.2g px), %ld of them differ; %ld pixels off the border differ\n",
              W, H, border, borderPx, borderDiffer, bad);
  std::printf("classes (pixel centres):");
  for (const auto& [cls, n] : classes) std::printf(" %d:%ld", cls, n);
  std::printf("; in a cast shadow: %ld\n", cast);
  bool ok = bad == 0;
  if (requireTones)
    for (int k = 1; k <= int(sc.levels.size()); ++k)
      for (int t = 1; t <= std::max(1, sc.tones); ++t)
        if (classes[100 * k + t] < 10) {
          std::printf("FAIL: level %d tone %d covers %ld pixels (the scene does not show every tone)\n", k, t, classes[100 * k + t]);
          ok = false;
        }
  if (cast < requireCast) {
    std::printf("FAIL: %ld pixels in a cast shadow, the test needs at least %ld\n", cast, requireCast);
    ok = false;
  }
  std::printf(ok ? "PASS\n" : "FAIL\n");
  return ok ? 0 : 1;
}
