// Problems found before evaluation name file:line:column and what was expected; run-time domain
// errors are flagged per point, which still gets a finite value.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace hfvox::test {
namespace {

using ::testing::HasSubstr;

TEST(CompileErrors, ASyntaxErrorNamesFileLineColumnAndWhatWasExpected) {
  std::string e = compile_error("my_model(x[3], a[1]) {\n  y = 1 +;\n  my_model = y;\n}\n");
  EXPECT_THAT(e, HasSubstr("bad.hf:2:10: error: expected an expression"));
}

TEST(CompileErrors, AMissingSemicolonIsReportedWhereTheNextTokenStarts) {
  std::string e = compile_error("my_model(x[3], a[1]) {\n  y = 1\n  my_model = y;\n}\n");
  EXPECT_THAT(e, HasSubstr("bad.hf:3:3: error: expected ';'"));
}

TEST(CompileErrors, AnUnterminatedIfNamesTheMissingEndif) {
  std::string e = compile_error("my_model(x[3], a[1]) {\n  if x[1] > 0 then y = 1;\n  my_model = 1;\n}\n");
  EXPECT_THAT(e, HasSubstr("bad.hf:3:3:"));
  EXPECT_THAT(e, HasSubstr("must be the last statement"));
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { if x[1] > 0 then y = 1; }"), HasSubstr("'else' or 'endif'"));
}

TEST(CompileErrors, AnUnterminatedBodyNamesTheMissingBrace) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = 1;"), HasSubstr("expected '}'"));
}

// Found by fuzz_compile: a 400-byte source whose loop writes two elements of a million-element
// array at run-time indices compiled to two million instructions (seconds).
TEST(CompileErrors, AModelThatCompilesToMoreInstructionsThanTheBoundIsRefusedAtTheStatementThatPassesIt) {
  const char* source =
      // (the loop's end depends on the point, so that it runs at run time, and p[k] is stored at an
      // index known only then: one instruction per element)
      "my_model(x[3], a[1]) {\n  array p[5000];\n  k = 1;\n  while (k < 3 + 0 * x[1]) loop\n    p[k] = x[1];\n"
      "    k = k + 1;\n  endloop;\n  my_model = p[1];\n}\n";
  CompileOptions small;
  small.max_instructions = 4000;
  try {
    Model::compile(source, "big.hf", small);
    FAIL() << "compiled";
  } catch (const CompileError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("big.hf:5:5: error: the model compiles to more than 4000 instructions"));
  }
  // the same model within the default bound compiles
  EXPECT_NO_THROW(Model::compile(source, "big.hf", CompileOptions{}));
}

TEST(CompileErrors, AnEmptyFileIsAnError) {
  EXPECT_THAT(compile_error(""), HasSubstr("bad.hf:1:1: error: expected an object definition"));
  EXPECT_THAT(compile_error("  -- only a comment\n"), HasSubstr("the file is empty"));
}

TEST(CompileErrors, AStrayCharacterIsNamed) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = 1 $ 2; }"), HasSubstr("1:37: error: unexpected character '$'"));
  EXPECT_THAT(compile_error(std::string("my_model(x[3], a[1]) { my_model = 1;\x01 }")), HasSubstr("byte 0x01"));
}

TEST(CompileErrors, UnknownFunctionsAreNamedWithTheirPositionAsWritten) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) {\n my_model = hfNoSuch(x, 1); }"),
              HasSubstr("bad.hf:2:13: error: unknown function 'hfNoSuch'"));
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = Zeta + 1; }"), HasSubstr("unknown variable 'Zeta'"));
}

TEST(CompileErrors, WrongArgumentCountsAreErrors) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = sqrt(1, 2); }"), HasSubstr("'sqrt' takes 1 argument, found 2"));
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = atan2(1); }"), HasSubstr("'atan2' takes 2 arguments, found 1"));
}

TEST(CompileErrors, AnArrayWhereANumberBelongsIsAnError) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = sqrt(x); }"), HasSubstr("'x' is an array"));
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = x; }"), HasSubstr("'x' is an array"));
}

TEST(CompileErrors, AssigningToXOrAIsAnError) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) {\n x[1] = 2; my_model = 1; }"),
              HasSubstr("bad.hf:2:2: error: cannot assign to x[]"));
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { a[1] = 2; my_model = 1; }"), HasSubstr("cannot assign to a[]"));
}

TEST(CompileErrors, AConstantIndexOutOfRangeIsCaughtBeforeEvaluation) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) {\n my_model = x[4]; }"),
              HasSubstr("bad.hf:2:15: error: index 4 is out of range for x[3]"));
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { array v[2]; v[2 + 1] = 1; my_model = 1; }"),
              HasSubstr("index 3 is out of range for v[2]"));
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = x[0]; }"), HasSubstr("index 0 is out of range"));
}

TEST(CompileErrors, AVariableMustBeAssignedBeforeItIsUsed) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { y = z + 1; z = 2; my_model = y; }"),
              HasSubstr("unknown variable 'z'"));
}

TEST(CompileErrors, AnArrayLiteralMustFillTheArray) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { array v[3]; v = [1, 2]; my_model = 1; }"),
              HasSubstr("the list has 2 values but 'v' holds 3"));
}

TEST(CompileErrors, AnObjectThatCallsItselfIsAnError) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = my_model(x, a); }"), HasSubstr("calls itself"));
}

TEST(CompileErrors, ObjectCallsCheckTheArraySizes) {
  EXPECT_THAT(compile_error("b(x[2], a[1]) { b = 1; }\nmy_model(x[3], a[1]) { my_model = b(x, a); }"),
              HasSubstr("object 'b' takes x[2], but 'x' has 3 values"));
}

TEST(CompileErrors, SeveralObjectsWithoutMyModelNeedAChoice) {
  std::string e = compile_error("p(x[3], a[1]) { p = 1; }\nq(x[3], a[1]) { q = 2; }");
  EXPECT_THAT(e, HasSubstr("--object"));
  EXPECT_THAT(e, HasSubstr("p, q"));
  CompileOptions opt;
  opt.object = "r";
  EXPECT_THAT(compile_error("p(x[3], a[1]) { p = 1; }", opt), HasSubstr("no object named 'r'"));
}

TEST(CompileErrors, MoreParametersThanTheObjectHasAreAnError) {
  CompileOptions opt;
  opt.params = {1, 2};
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = 1; }", opt), HasSubstr("2 parameters given"));
}

TEST(CompileErrors, AskingForAnAttributeTheObjectLacksIsAnError) {
  CompileOptions opt;
  opt.outputs.s = {4};
  EXPECT_THAT(compile_error("my_model(x[3], a[1], s[3]) { my_model = 1; }", opt), HasSubstr("s[4] was asked for"));
}

TEST(CompileErrors, TheObjectsValueMustComeLast) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = 1; y = 2; }"), HasSubstr("must be its last statement"));
}

// ---- run time ----
TEST(RunTimeErrors, EachDomainErrorIsFlaggedWithAFiniteValue) {
  struct Case {
    const char* expr;
    double x;
    ErrorKind kind;
  } cases[] = {
      {"1 / x[1]", 1e-7, ErrorKind::DivisionByZero}, {"log(x[1])", 0, ErrorKind::LogDomain},
      {"logd(x[1])", -1, ErrorKind::LogDomain},      {"sqrt(x[1])", -1, ErrorKind::SqrtDomain},
      {"asin(x[1])", 1.5, ErrorKind::AsinAcosDomain}, {"acos(x[1])", -2, ErrorKind::AsinAcosDomain},
      {"x[1] ^ 1.5", -1, ErrorKind::PowDomain},      {"mod(3, x[1])", 0.2, ErrorKind::DivisionByZero},
      {"tan(x[1])", M_PI / 2, ErrorKind::DivisionByZero}, {"exp(x[1])", 1000, ErrorKind::Overflow},
  };
  for (const Case& c : cases) {
    Point p = at(c.expr, {c.x, 0, 0});
    EXPECT_TRUE(p.has(c.kind)) << c.expr;
    EXPECT_TRUE(std::isfinite(p.values[0])) << c.expr;
  }
}

TEST(RunTimeErrors, DivisionJustAboveEpsIsFine) {
  Point p = at("1 / x[1]", {2e-6, 0, 0});
  EXPECT_EQ(p.errors, 0u);
  EXPECT_DOUBLE_EQ(p.values[0], 5e5);
}

TEST(RunTimeErrors, AnErrorOnTheBranchNotTakenIsNotCounted) {
  std::string m = model_with("if x[1] > 0 then y = sqrt(x[1]); else y = log(-x[1]); endif;\nmy_model = y;");
  auto r = run(m, {{-1, 0, 0}, {4, 0, 0}, {0, 0, 0}});
  EXPECT_EQ(r[0].errors, 0u);
  EXPECT_EQ(r[1].errors, 0u);
  EXPECT_DOUBLE_EQ(r[1].values[0], 2.0);
  EXPECT_TRUE(r[2].has(ErrorKind::LogDomain));  // x = 0 takes the else branch: log(0)
}

TEST(RunTimeErrors, ErrorsStayWithTheirPoint) {
  auto r = run(model_with("my_model = sqrt(x[1]);"), {{1, 0, 0}, {-1, 0, 0}, {4, 0, 0}});
  EXPECT_EQ(r[0].errors, 0u);
  EXPECT_NE(r[1].errors, 0u);
  EXPECT_EQ(r[2].errors, 0u);
}

TEST(RunTimeErrors, ConstantErrorsAreStillCountedAtRunTime) {
  EXPECT_TRUE(at("sqrt(-1) + x[1]").has(ErrorKind::SqrtDomain));
}

}  // namespace
}  // namespace hfvox::test

namespace hfvox::test {
namespace {

TEST(CompileErrors, AbsurdNestingIsAnErrorNotACrash) {
  std::string deep(100000, '(');
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = " + deep + "1; }"), ::testing::HasSubstr("nested too deeply"));
  std::string ifs;
  for (int i = 0; i < 2000; ++i) ifs += "if x[1] > 0 then ";
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { " + ifs + " my_model = 1; }"), ::testing::HasSubstr("nested too deeply"));
}

TEST(CompileErrors, ArraySizesMustBeSensible) {
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { array v[0]; my_model = 1; }"), ::testing::HasSubstr("from 1 to 1000000"));
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { array v[1e9]; my_model = 1; }"), ::testing::HasSubstr("from 1 to 1000000"));
  EXPECT_THAT(compile_error("my_model(x[0], a[1]) { my_model = 1; }"), ::testing::HasSubstr("the size of x[]"));
}

}  // namespace
}  // namespace hfvox::test

namespace hfvox::test {
namespace {

TEST(Limits, ALongChainOfOperationsCompilesWithoutExhaustingTheStack) {
  std::string chain = "x[1]";
  for (int i = 0; i < 200000; ++i) chain += " + 1";
  EXPECT_EQ(value(chain, {0.5, 0, 0}), 200000.5);
}

TEST(Limits, DeepNestingWithinTheLimitCompilesAndComputes) {
  std::string e = "x[1]";
  for (int i = 0; i < 240; ++i) e = "-(1 - " + e + ")";  // 480 of the 500 parser levels
  EXPECT_EQ(value(e, {0.5, 0, 0}), 0.5 - 240);  // each level subtracts 1
}

TEST(CompileErrors, NestingBeyondTheLimitIsAnErrorNotACrash) {
  std::string e = "x[1]";
  for (int i = 0; i < 1200; ++i) e = "sqrt(" + e + ")";
  EXPECT_THAT(compile_error("my_model(x[3], a[1]) { my_model = " + e + "; }"), ::testing::HasSubstr("nested too deeply"));
}

}  // namespace
}  // namespace hfvox::test
