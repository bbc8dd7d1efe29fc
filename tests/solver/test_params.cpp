// The parameter table: defaults are the paper's case; bad input names the parameter.
#include <gtest/gtest.h>

#include <set>

#include "solver/params.hpp"

using namespace adl;

TEST(ParamTable, EveryEntryIsComplete) {
  std::set<std::string> names;
  for (const auto& p : param_table()) {
    EXPECT_FALSE(p.name.empty());
    EXPECT_TRUE(names.insert(p.name).second) << "duplicate " << p.name;
    EXPECT_FALSE(p.unit.empty()) << p.name;
    EXPECT_FALSE(p.doc.empty()) << p.name;
    EXPECT_FALSE(p.group.empty()) << p.name;
    if (p.kind == ParamKind::Choice) {
      EXPECT_LT(p.default_value, double(p.choices.size())) << p.name;
    } else {
      EXPECT_LE(p.min, p.default_value) << p.name;
      EXPECT_GE(p.max, p.default_value) << p.name;
    }
  }
}

TEST(ParamTable, DefaultsAreThePapersCase) {
  const Params p;
  EXPECT_EQ(p.real("rho0"), 1.7e-14);
  EXPECT_EQ(p.real("sound_speed"), 300.0);
  EXPECT_EQ(p.real("alpha0"), 1.0);
  EXPECT_EQ(p.real("gamma_ad"), 3.5e10);
  EXPECT_EQ(p.real("ion_c"), 7.5e-15);
  EXPECT_EQ(p.real("ion_c_prime"), 4e-44);
  EXPECT_EQ(p.real("mu_neutral"), 2.3);
  EXPECT_EQ(p.real("mu_ion"), 30.0);
  EXPECT_TRUE(p.changed().empty());
}

TEST(ParamTable, UnknownNameSuggestsNearest) {
  Params p;
  try {
    p.assign("alpah0=2");
    FAIL() << "no error for a misspelt name";
  } catch (const ParamError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'alpah0'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'alpha0'"), std::string::npos) << msg;
  }
  EXPECT_EQ(nearest_param_name("completely_unrelated_words"), "");
}

TEST(ParamTable, OutOfRangeNamesTheRange) {
  Params p;
  try {
    p.set("alpha0", -1.0);
    FAIL() << "negative alpha0 accepted";
  } catch (const ParamError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("alpha0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[0, 100]"), std::string::npos) << msg;
  }
  EXPECT_EQ(p.real("alpha0"), 1.0) << "a rejected value must not change the parameter";
  EXPECT_THROW(p.set("fd_points", 100.5), ParamError);  // integer
  EXPECT_THROW(p.set("fd_points", std::string_view("1e9")), ParamError);
  EXPECT_THROW(p.set("rho0", std::string_view("dense")), ParamError);
  EXPECT_THROW(p.set("rho0", std::string_view("1e-14kg")), ParamError);
  EXPECT_THROW(p.assign("rho0"), ParamError);  // no '='
}

TEST(ParamTable, ValidAssignmentIsRecorded) {
  Params p;
  p.assign("alpha0=4");
  p.assign("ion_c_prime=0");
  EXPECT_EQ(p.real("alpha0"), 4.0);
  EXPECT_EQ(p.real("ion_c_prime"), 0.0);
  EXPECT_EQ(p.changed().size(), 2u);
  EXPECT_EQ(p.tilde_units().eps_tilde, 0.0);
}

TEST(ParamTable, MarkdownListsEveryParameter) {
  const std::string md = params_markdown();
  for (const auto& p : param_table()) EXPECT_NE(md.find("`" + p.name + "`"), std::string::npos);
}
