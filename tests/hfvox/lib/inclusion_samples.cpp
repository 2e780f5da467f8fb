#include "inclusion_samples.h"

namespace hfvox::lib::testing {

namespace {

using V = std::vector<double>;

const V x = {0.3, -0.7, 1.1};
const V c0 = {0, 0, 0}, c1 = {0.5, -0.25, 1}, c2 = {-1, 2, -0.5};
const V o3 = {0, 0, 0};

// The steam model's skeleton (models/steam.hf).
const V steam_vertex = {0, -6, 0, 0, -5, 0, 0, -4, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 0, 4, 0, 0, 6, 0, 0, 8, 0, 0, 10, 0};
const V steam_s = {1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5};
// The thin smoke's bent skeleton (models/thinsmoke.hf).
const V thin_vertex = {0, -8, 0, -2, -6, 0, -1.7, -4, 0, -1, -2, 0, -0.3, 0, 0,
                       0, 2,  0, -0.3, 4, 0, -1,   6, 0, -1.4, 8, 0, -1, 10, 0};

std::map<std::string, std::vector<Sample>> make() {
  const V bx = {0, 1, -0.5}, by = {0, 0.5, -1}, bz = {0, -0.5, 0.75};
  const V ba = {1, 2, 0.5}, bb = {1, 0.8, 1.5}, bd = {1.5, 1, 2};
  const V src = {0, 0, 0, 1, 1, 0}, dst = {0.5, 0.2, -0.1, 1.2, 0.8, 0.3}, bw = {1, 1.5, 0.8, 2, 1, 1};
  const V p1 = {0, 0, 0, 1, 0.5, -0.5}, s2 = {1, 2};
  const V b1 = {-1, 0, 0, 0, -1, 0.5}, e1 = {1, 0.2, 0, 0.3, 1, 0.5}, sl = {1.5, 0.8};
  const V tri = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0.5, 0.5, -0.5, 1, 0, 0.2, -1, 1};
  const V cv = {0, -1, 0, 0, 0, 0.2, 0.5, 1, 0, 1, 1.5, -0.5}, sc = {1.5, 1, 2};
  const V mv = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0.5}, mt = {1, 2, 3, 2, 4, 3}, ms = {1, 1.5};
  const V box = {-2, -2, -2, 2, 2, 2}, box2 = {-1, -3, -0.5, 2.5, 1, 3};
  const V w = {1, -1, 0.5, 2, -0.5, 1.5, 0, 1, -2, 0.25, 1, -1};
  const V w2 = {1, 0, -1, 0.5, 2, 0.5, -1, 0, 1, 0, 1, 0, 1, -3, 1, 0, 1, 0, -1, 0, 1, 0.5, 2, 0.5, 1, 0, -1};
  const V blk = {0.5, 0.7, 0.3}, gap = {0.2, 0.1, 0.4}, ca = {1, 0, 0}, cb = {0, 0.5, 1};
  const V cols = {1, 0, 0, 0.5, 1, 0, 0, 0, 1}, prob = {0, 0.4, 1};
  const V cols4 = {1, 0, 0, 0, 0.7, 0, 0, 0, 1, 0.5, 0.5, 0.5}, prob4 = {0, 0.3, 0.6, 1};
  const V knots = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  const V knots6 = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 0.5, 0.2, 0.9};
  const V lut = {0, 0.3, 0.7}, lcol = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const std::vector<int> f12 = {0, 1};
  std::map<std::string, std::vector<Sample>> m;
  // primitives
  m["hfsphere"] = {{{x, c0, {1}}}, {{x, c1, {2.5}}}};
  m["hfellipsoid"] = {{{x, c0, {1}, {2}, {0.5}}}, {{x, c2, {3}, {0.7}, {1e-6}}}};
  for (const char* n : {"hfcylinderx", "hfcylindery", "hfcylinderz"}) m[n] = {{{x, c1, {1}}}};
  for (const char* n : {"hfellcylx", "hfellcyly", "hfellcylz"}) m[n] = {{{x, c1, {1}, {2}}}, {{x, c0, {0}, {1}}}};
  for (const char* n : {"hftorusx", "hftorusy", "hftorusz"}) m[n] = {{{x, c0, {1.5}, {0.5}}}, {{x, c2, {0.5}, {1}}}};
  m["hfblock"] = {{{x, c2, {2}, {1}, {3}}}, {{x, c0, {0}, {0.5}, {0.5}}}};
  m["hfsuperell"] = {{{x, c0, {1}, {1.5}, {2}, {0.5}, {0.5}}}, {{x, c1, {2}, {1}, {1}, {1}, {2.5}}},
                     {{x, c0, {1}, {1}, {1}, {4}, {0.1}}}, {{x, c0, {1}, {1}, {1}, {-0.5}, {1}}}};
  for (const char* n : {"hfconex", "hfconey", "hfconez"}) m[n] = {{{x, c0, {0.5}}}, {{x, c0, {0}}}};
  for (const char* n : {"hfellconex", "hfellconey", "hfellconez"}) m[n] = {{{x, c1, {0.5}, {1.5}}}};
  m["hfnoiseg"] = {{{x, {2.5}, {0.7}, {1.4}}}, {{x, {1}, {3}, {0.2}}}};
  m["hfsawtooth"] = {{{{0.3}, {5}, {1}, {0.5}}}, {{{0.2}, {12}, {0.5}, {1.5}}}, {{{0.1}, {1}, {1}, {1}}},
                     {{{0.7}, {100}, {1}, {1}}}, {{{0.5}, {5}, {0}, {1}}}};
  // blobs
  m["hfblobby"] = {{{x, bx, by, bz, ba, bb, {0.5}}}, {{x, bx, by, bz, {-1, 2, 0.5}, {1, -0.8, 0}, {0.1}}}};
  m["hfmetaball"] = {{{x, bx, by, bz, bb, bd, {0.3}}}, {{x, bx, by, bz, ba, {1, 0, -1}, {0.2}}}};
  m["hfsoft"] = {{{x, bx, by, bz, bd, {0.4}}}, {{x, bx, by, bz, {1, 0, 2}, {0.1}}}};
  // transformations
  m["hfscale3d"] = {{{x, {2}, {0.5}, {1.5}}}, {{x, {1e-6}, {1}, {-1}}}};
  m["hfshift3d"] = {{{x, {0.5}, {-1}, {2}}}};
  for (const char* n : {"hfrotate3dx", "hfrotate3dy", "hfrotate3dz"}) m[n] = {{{x, {0.7}}}, {{x, {-2.5}}}};
  for (const char* n : {"hftwistx", "hftwisty", "hftwistz"})
    m[n] = {{{x, {-1}, {2}, {0.3}, {1.1}}}, {{x, {1}, {1}, {0.3}, {1.1}}}};
  m["hfstretch3d"] = {{{x, {0.5, -0.5, 1}, {2}, {0.5}, {3}}}, {{x, c0, {1}, {1e-6}, {1}}}};
  for (const char* n : {"hftaperx", "hftapery", "hftaperz"})
    m[n] = {{{x, {-1}, {1}, {0.5}, {1.5}}}, {{x, {0}, {0}, {1}, {2}}}, {{x, {-1}, {1}, {-1}, {1}}}};
  m["hfspacemapcubic"] = {{{x, src, dst, bw}}, {{x, src, dst, {1, 0, 1, 1, 1, 1}}}};
  m["hfspacemapexp"] = m["hfspacemapcubic"];
  // blends
  for (const char* n : {"hfblenduni", "hfblendint"})
    m[n] = {{{{0.3}, {-0.2}, {1}, {1}, {1}}, f12}, {{{0.3}, {-0.2}, {0.5}, {2}, {0.3}}, f12},
            {{{0.3}, {-0.2}, {1}, {0}, {1}}, f12}};
  // convolution
  m["hfconvpoint"] = {{{x, p1, s2, {0.1}}}};
  m["hfconvline"] = {{{x, b1, e1, sl, {0.2}}}, {{x, c0, c0, {1}, {0}}}};
  m["hfconvliner"] = {{{x, b1, e1, {0.5}}}, {{x, b1, e1, {2}}}, {{x, b1, e1, {0}}}, {{x, e1, b1, {-0.3}}}};
  m["hfconvarc"] = {
      {{x, {0, 0, 0, 0.5, 0.5, 0}, {1, 0.5}, {90, 270}, {0, 0, 1, 1, 0, 0}, {0, 30}, {1, 2}, {0.1}}},
      {{x, {0.1, -0.2, 0.3}, {0.8}, {150}, {0.3, 1, 0.2}, {45}, {1.5}, {0.2}}},
      {{x, {0.1, -0.2, 0.3}, {0.8}, {400}, {0.3, 1, 0.2}, {-60}, {1.5}, {0}}},
      {{x, c0, {1}, {90}, {-1e-6, -1e-6, -1e-6}, {0}, {1}, {0}}},
      {{x, {0.2, 0.1, -0.1}, {-0.7}, {200}, {1, 0.2, 0.3}, {20}, {1.2}, {0.05}}}};  // r < 0: the arc reflected
  m["hfconvtriangle"] = {{{x, tri, {1, 2}, {0.05}}}, {{x, {0, 0, 0, 1, 0, 0, 2, 0, 0}, {1}, {0}}},
                         {{x, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {-1.3}, {0}}}};
  m["hfconvcurve"] = {{{x, cv, sc, {0.1}}}, {{x, steam_vertex, steam_s, {0.1}}},
                      {{x, thin_vertex, {1, 1, 1, 1, 1, 1, 1, 1, 1}, {1}}}, {{x, {0, 0, 0, 0, 0, 0, 1, 0, 0}, {1, 1}, {0}}}};
  m["hfconvmesh"] = {{{x, mv, mt, ms, {0.1}}}, {{x, mv, {1, 2, 5}, {1}, {0}}}};
  m["hfbeziervolume"] = {{{x, {2}, {3}, {2}, box, w}}, {{x, {3}, {3}, {3}, box2, w2}},
                         {{x, {2}, {2}, {2}, {0, 0, 0, 0, 1, 1}, {1, 2, 3, 4, 5, 6, 7, 8}}},
                         {{x, {0}, {2}, {2}, box, w}}};
  // distances
  for (const char* n : {"hfdconex", "hfdconey", "hfdconez"}) m[n] = {{{x, c0, {0.5}}}, {{x, c2, {2}}}};
  m["hfdcylinder"] = {{{x, c1, c2, {0.8}}}, {{x, c1, c0, {1}}}};
  m["hfdellipsoid"] = {{{x, c0, {1}, {2}, {0.5}}}, {{x, c1, {1}, {1}, {1}}}, {{x, c0, {1e-6}, {1}, {1}}}};
  for (const char* n : {"hfdtorusx", "hfdtorusy", "hfdtorusz"}) m[n] = {{{x, c0, {1.5}, {0.5}}}};
  for (const char* n : {"hfduni", "hfdint", "hfdsub"})
    m[n] = {{{{0.3}, {0.2}, {0.5}, {0.3}}, f12}, {{{-0.3}, {-0.4}, {1}, {0.785}}, f12},
            {{{0.3}, {-0.4}, {2}, {0}}, f12}, {{{1e-8}, {0.5}, {0.5}, {0.3}}, f12},
            {{{0.6}, {0.7}, {0.5}, {0.3927}}, f12}};
  for (const char* n : {"hfdblenduni", "hfdblendint"})
    m[n] = {{{{0.3}, {0.1}, {0.5}}, f12}, {{{-1}, {2}, {0.25}}, f12}, {{{1}, {1}, {-0.5}}, f12}};
  // attributes
  m["hfa_wave"] = {{{{0.3}, {0.2}, {0.8}, {3}}}, {{{0.1}, {0.9}, {0.1}, {0.5}}}};
  m["hfa_checkerboard"] = {{{x, blk, gap, o3, ca, cb}}, {{x, {0.5, 0, 0.3}, {0.2, 0, 0.4}, o3, ca, cb}}};
  m["hfa_union"] = {{{{0.3}, {-0.2}, o3, {0.2, 0.4, 0.6}, {1, 0.8, 0}, {2}}, f12},
                    {{{-0.3}, {-0.2}, o3, {0.2, 0.4, 0.6}, {1, 0.8, 0}, {3}}, f12},
                    {{{0.1}, {0.2}, o3, {0.2, 0.4, 0.6}, {1, 0.8, 0}, {4}}, f12},
                    {{{0.1}, {0.2}, o3, {0.2, 0.4, 0.6}, {1, 0.8, 0}, {7}}, f12}};
  m["hfa_crackles"] = {{{x, o3, {0.8}, cols, prob}}, {{x, o3, {2}, cols4, prob4}}};
  m["hfa_circles"] = {{{x, o3, cols, prob}}, {{x, o3, cols4, prob4}}};
  m["hfa_noiseg"] = {{{x, {1.5}, {0.7}}}, {{x, {4}, {0.1}}}};
  m["hfa_noisep"] = {{{x}}};
  m["hfa_turbulence"] = {{{x, {1.5}}}, {{x, {1.05}}}, {{x, {4.7}}}, {{x, {0.5}}}};
  m["hfa_setcolor"] = {{{{0.2}, o3, {0.1}, {0.2}, {0.3}}}};
  m["hfa_setattributes"] = {{{{-0.1}, {5, 6}, {0.25, 0.75}}}};
  for (const char* n : {"hfa_lerp", "hfa_cerp"})
    m[n] = {{{o3, {0.2, 0.4, 0.6}, {1, 0.8, 0}, {0.3}, {-1}, {1}}, {3}},
            {{o3, {0.2, 0.4, 0.6}, {1, 0.8, 0}, {0.3}, {1}, {1}}, {3}}};
  m["hfa_clamp"] = {{{{0.3}, {-0.5}, {0.5}}}, {{{0.3}, {1}, {-1}}}};
  m["hfa_floor"] = {{{{-1.5}}}};
  m["hfa_pulse"] = {{{{0.3}, {1}, {-1}}}};
  m["hfa_lookuptable"] = {{{{0.4}, o3, lcol, lut}}, {{{0.4}, o3, lcol, {0.7, 0.3, 0.5}}}};
  m["hfa_smoothlookuptable"] = m["hfa_lookuptable"];
  m["hfa_step"] = {{{{0.3}, {0.25}}}};
  m["hfa_smoothstep"] = {{{{0.3}, {-1}, {1.5}}}, {{{1}, {2}, {3}, {0.3}, {-0.5}, {2}}, {3}}, {{{1}, {1}, {1}}}};
  m["hfa_modulo"] = {{{{0.7}, {1.5}}}, {{{-2.2}, {-0.7}}}, {{{0.5}, {0}}}};
  m["hfa_spline"] = {{{o3, knots, {0.3}, {-2}, {2.5}}, {2}}, {{o3, knots6, {0.3}, {0}, {1}}, {2}},
                     {{o3, knots, {0.3}, {1}, {1}}, {2}}};
  m["hfa_rgbtohsv"] = {{{{0.2, 0.7, 0.4}, o3}}, {{{0.5, 0.5, 0.5}, o3}}};
  m["hfa_hsvtorgb"] = {{{{150, 0.6, 0.9}, o3}}, {{{-30, 0.5, 0.5}, o3}}, {{{450, 1, 1}, o3}}};
  return m;
}

}  // namespace

const std::map<std::string, std::vector<Sample>>& inclusion_samples() {
  static const std::map<std::string, std::vector<Sample>> samples = make();
  return samples;
}

}  // namespace hfvox::lib::testing
