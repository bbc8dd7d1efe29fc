// The parameter table: defaults are the paper's case; bad input names the parameter.
#include <gtest/gtest.h>

#include <set>

#include "solver/core/params.hpp"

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

TEST(ParamTable, EveryChoiceIsAnEnumeration) {
  for (const auto& p : param_table()) {
    if (p.kind != ParamKind::Choice) continue;
    EXPECT_NE(p.choice_type, nullptr) << p.name << " is not declared with choice_spec<E>";
    EXPECT_EQ(p.choice_values.size(), p.choices.size()) << p.name;
    EXPECT_GE(p.default_value, 0.0) << p.name << ": its default is not one of its choices";
    const std::set<int> distinct(p.choice_values.begin(), p.choice_values.end());
    EXPECT_EQ(distinct.size(), p.choices.size()) << p.name << ": two names, one enumerator";
  }
}

enum class Colour { Red, Green };
enum class Shape { Round, Square };

TEST(ParamTable, ChoiceGivesItsEnumeratorAndRefusesAnotherEnumeration) {
  const ParamSpec spec = choice_spec<Colour>("colour", Colour::Green,
                                             {{Colour::Green, "green"}, {Colour::Red, "red"}},
                                             "a test choice", "test");
  EXPECT_EQ(spec.choices, (std::vector<std::string>{"green", "red"}));
  EXPECT_EQ(spec.default_value, 0.0);
  EXPECT_EQ(spec.choice_values, (std::vector<int>{1, 0}));
  EXPECT_EQ(spec.choice_type, &kChoiceTag<Colour>);
  EXPECT_NE(spec.choice_type, &kChoiceTag<Shape>);
  Params p;
  EXPECT_EQ(p.choice("grid_edge"), "surface");
  p.set("grid_edge", std::string_view("truncated"));
  EXPECT_THROW(p.choice_as<Shape>("grid_edge"), std::logic_error);
  EXPECT_THROW(p.choice_as<Shape>("alpha0"), std::logic_error);
}

TEST(ParamTable, MidRunColumnNamesKnownSolvers) {
  const std::set<std::string> solvers{"fd", "grid", "sph"};
  int mid_run = 0;
  for (const auto& p : param_table())
    for (const auto& s : p.mid_run) {
      EXPECT_TRUE(solvers.count(s)) << p.name << ": unknown solver " << s;
      ++mid_run;
    }
  EXPECT_GT(mid_run, 0);
  EXPECT_TRUE(find_param("ion_c")->acts_mid_run_in("sph"));
  EXPECT_FALSE(find_param("ion_c")->acts_mid_run_in("fd"));  // it sets the fd's time unit
  EXPECT_FALSE(find_param("sph_particles")->acts_mid_run_in("sph"));
  EXPECT_EQ(describe_mid_run(*find_param("sph_particles")), "no (on restart)");
  EXPECT_EQ(describe_mid_run(*find_param("ion_c_prime")), "fd, grid, sph");
}

TEST(ParamTable, NumbersAreStrictDecimals) {
  double v = 0.0;
  for (const char* ok : {"1", "-2.5", "+3.", ".5", "1e-14", "4E+2", "0"}) {
    EXPECT_TRUE(parse_decimal(ok, v)) << ok;
  }
  EXPECT_TRUE(parse_decimal("1e-14", v) && v == 1e-14);
  for (const char* bad : {"", "0x10", "inf", "nan", " 1", "1 ", "1e", "e5", ".", "1.2.3",
                          "1e400", "--1", "1,5", "16kg"}) {
    EXPECT_FALSE(parse_decimal(bad, v)) << bad;
  }
  Params p;
  EXPECT_THROW(p.set("alpha0", std::string_view("0x10")), ParamError);
  EXPECT_EQ(p.real("alpha0"), 1.0);
}

TEST(ParamTable, NonIntegerIsCalledNotAnInteger) {
  Params p;
  try {
    p.set("sph_particles", std::string_view("1000.5"));
    FAIL() << "1000.5 particles accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("not an integer"), std::string::npos) << e.what();
  }
}
