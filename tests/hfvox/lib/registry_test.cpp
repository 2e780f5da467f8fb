#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <string>
#include <vector>

#include "lib/library.h"

namespace hfvox::lib {
namespace {

// The original interpreter's function table (int_global.c), as HyperFun users spell the names.
const char* const kOriginalTable[] = {
    "hfSphere", "hfEllipsoid", "hfTorusZ", "hfTorusX", "hfTorusY", "hfEllCylX", "hfEllCylY",
    "hfEllCylZ", "hfCylinderX", "hfCylinderY", "hfCylinderZ", "hfBlock", "hfBlobby", "hfMetaball",
    "hfSoft", "hfScale3D", "hfShift3D", "hfRotate3DZ", "hfRotate3DY", "hfRotate3DX", "hfBlendUni",
    "hfBlendInt", "hfTwistZ", "hfTwistY", "hfTwistX", "hfStretch3D", "hfTaperZ", "hfTaperY",
    "hfTaperX", "hfConvPoint", "hfConvLine", "hfConvArc", "hfConvTriangle", "hfBezierVolume",
    "hfConvLineR", "hfConvCurve", "hfConvMesh", "hfNoiseG", "hfSuperell", "hfConeX", "hfConeY",
    "hfConeZ", "hfEllConeX", "hfEllConeY", "hfEllConeZ", "hfSpaceMapCubic", "hfSpaceMapExp",
    "hfA_Wave", "hfA_CheckerBoard", "hfA_Union", "hfA_Crackles", "hfA_Circles", "hfA_NoiseG",
    "hfA_NoiseP", "hfA_Turbulence", "hfA_SetColor", "hfA_SetAttributes", "hfA_Lerp", "hfA_Cerp",
    "hfA_Clamp", "hfA_Floor", "hfA_Pulse", "hfA_LookUpTable", "hfA_SmoothLookUpTable", "hfA_Step",
    "hfA_SmoothStep", "hfA_Modulo", "hfA_Spline", "hfA_RGBToHSV", "hfA_HSVToRGB", "hfDConeX",
    "hfDConeY", "hfDConeZ", "hfDCylinder", "hfDEllipsoid", "hfDTorusX", "hfDTorusY", "hfDTorusZ",
    "hfDUni", "hfDInt", "hfDSub", "hfDBlendUni", "hfDBlendInt", "hfSawtooth"};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

TEST(Registry, EveryFunctionOfTheOriginalTableIsFoundByItsLowerCaseName) {
  for (const char* name : kOriginalTable) {
    const Function* f = find_function(lower(name));
    ASSERT_NE(f, nullptr) << name;
    EXPECT_EQ(f->name, lower(name));
  }
}

TEST(Registry, HoldsExactlyTheOriginalTableWithoutDuplicates) {
  std::set<std::string> names;
  for (const Function& f : all_functions()) EXPECT_TRUE(names.insert(std::string(f.name)).second) << f.name;
  EXPECT_EQ(names.size(), std::size(kOriginalTable));
}

TEST(Registry, NamesAreLowerCase) {
  for (const Function& f : all_functions()) EXPECT_EQ(std::string(f.name), lower(std::string(f.name)));
}

TEST(Registry, UnknownAndMixedCaseNamesAreNotFound) {
  EXPECT_EQ(find_function("hfnosuchthing"), nullptr);
  EXPECT_EQ(find_function("hfSphere"), nullptr);  // callers lower-case first
  EXPECT_EQ(find_function(""), nullptr);
}

TEST(Registry, ParameterKindsAreSane) {
  for (const Function& f : all_functions()) {
    EXPECT_NE(f.fn, nullptr) << f.name;
    ASSERT_FALSE(f.params.empty()) << f.name;
    bool seen_optional = false;
    for (const Param& p : f.params) {
      if (p.kind == ParamKind::Scalar) {
        EXPECT_EQ(p.min_size, 0) << f.name;
      } else {
        EXPECT_GE(p.min_size, 1) << f.name;  // every array is read at least once
      }
      if (seen_optional) {
        EXPECT_TRUE(p.optional) << f.name << ": only trailing parameters may be optional";
      }
      seen_optional = seen_optional || p.optional;
    }
  }
}

TEST(Registry, EveryArrayTheOriginalWritesIsDeclaredInOut) {
  // The transformations' xt, the setters' output, and the arrays the original changes although
  // its documentation only reads them: hfConvArc's theta and angle, the colour table of
  // hfA_Crackles and hfA_Circles.
  const struct {
    const char* name;
    std::vector<int> indices;
  } in_out[] = {{"hfscale3d", {0}},       {"hfshift3d", {0}},          {"hfrotate3dx", {0}},
                {"hfrotate3dy", {0}},     {"hfrotate3dz", {0}},        {"hftwistx", {0}},
                {"hftwisty", {0}},        {"hftwistz", {0}},           {"hfstretch3d", {0}},
                {"hftaperx", {0}},        {"hftapery", {0}},           {"hftaperz", {0}},
                {"hfspacemapcubic", {0}}, {"hfspacemapexp", {0}},      {"hfconvarc", {3, 5}},
                {"hfa_checkerboard", {3}}, {"hfa_union", {2}},         {"hfa_crackles", {1, 3}},
                {"hfa_circles", {1, 2}},  {"hfa_setcolor", {1}},       {"hfa_setattributes", {1}},
                {"hfa_lerp", {0}},        {"hfa_cerp", {0}},           {"hfa_lookuptable", {1}},
                {"hfa_smoothlookuptable", {1}}, {"hfa_spline", {0}},   {"hfa_rgbtohsv", {1}},
                {"hfa_hsvtorgb", {1}}};
  int declared = 0, count = 0;
  for (const auto& e : in_out) {
    const Function* f = find_function(e.name);
    ASSERT_NE(f, nullptr) << e.name;
    for (int i = 0; i < static_cast<int>(f->params.size()); ++i) {
      const bool listed = std::find(e.indices.begin(), e.indices.end(), i) != e.indices.end();
      EXPECT_EQ(f->params[i].kind == ParamKind::ArrayInOut, listed) << e.name << " parameter " << i;
    }
    declared += static_cast<int>(e.indices.size());
    EXPECT_EQ(f->batch, nullptr) << e.name << ": a batch entry point would skip the write-back";
  }
  for (const Function& f : all_functions())
    for (const Param& p : f.params) count += p.kind == ParamKind::ArrayInOut;
  EXPECT_EQ(count, declared) << "no other function modifies an argument";
}

TEST(Registry, TheSteamModelsCallsHaveTheThesisSignatures) {
  const Function* curve = find_function("hfconvcurve");
  ASSERT_NE(curve, nullptr);
  ASSERT_EQ(curve->params.size(), 4u);
  EXPECT_EQ(curve->params[0].kind, ParamKind::Array);
  EXPECT_EQ(curve->params[1].kind, ParamKind::Array);
  EXPECT_EQ(curve->params[2].kind, ParamKind::Array);
  EXPECT_EQ(curve->params[3].kind, ParamKind::Scalar);
  const int steam_sizes[] = {3, 30, 9, 1};
  EXPECT_EQ(curve->check(steam_sizes, 4), nullptr);
  const int short_vect[] = {3, 27, 9, 1};
  EXPECT_NE(curve->check(short_vect, 4), nullptr) << "9 segments need 10 vertices";

  const Function* turb = find_function("hfa_turbulence");
  ASSERT_NE(turb, nullptr);
  ASSERT_EQ(turb->params.size(), 2u);
  EXPECT_EQ(turb->params[0].kind, ParamKind::Array);
  EXPECT_EQ(turb->params[1].kind, ParamKind::Scalar);
}

TEST(Registry, SizeChecksNameWhatIsWrong) {
  const Function* sphere = find_function("hfsphere");
  const int two_d[] = {2, 3, 1};
  const char* why = sphere->check(two_d, 3);
  ASSERT_NE(why, nullptr);
  EXPECT_NE(std::string(why).find("3 coordinates"), std::string::npos) << why;
  const Function* blobby = find_function("hfblobby");
  const int ragged[] = {3, 2, 2, 3, 2, 2, 1};
  ASSERT_NE(blobby->check(ragged, 7), nullptr);
}

}  // namespace
}  // namespace hfvox::lib
