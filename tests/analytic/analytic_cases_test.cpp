// The [physical] and [analytic] case-file sections and the printed-matrix reader.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include "casefile/case_error.hpp"
#include "casefile/case_file.hpp"
#include "casefile/printed_values.hpp"

namespace pkm::casefile {
namespace {

const std::string kCase = std::string(PKM_SOURCE_DIR) + "/cases/config1_home.toml";

TEST(PhysicalSection, ShippedCaseCarriesTable2) {
  const auto root = toml::parse_file(std::string(PKM_PRINTED_VALUES));
  const auto c = load_case(kCase);
  EXPECT_EQ(c.physical.youngs_modulus_pa, root["table2_physical"]["E"].value<double>().value());
  EXPECT_EQ(c.physical.link_area_m2, root["table2_physical"]["A"].value<double>().value());
  EXPECT_EQ(c.physical.r_joint_stiffness_n_per_m, root["table2_physical"]["Krp"].value<double>().value());
  EXPECT_DOUBLE_EQ(c.physical.screw_pitch_diameter_m, root["table2_physical"]["ds"].value<double>().value());
  EXPECT_EQ(c.analytic.model, analytic::ModelKind::paper);
}

TEST(PhysicalSection, BadValuesNameTheKey) {
  try {
    (void)load_case(kCase, {"physical.youngs_modulus_pa=-1"});
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("youngs_modulus_pa"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)load_case(kCase, {"physical.bogus_key=1"}), CaseError);
  EXPECT_THROW((void)load_case(kCase, {"analytic.model=fancy"}), CaseError);
  EXPECT_THROW((void)load_case(kCase, {"analytic.model=consistent", "analytic.actuation_row_scaling=none"}), CaseError);
  EXPECT_EQ(load_case(kCase, {"analytic.reference_point=end_link_tip"}).analytic.reference_point,
            analytic::ReferencePoint::end_link_tip);
}

TEST(PrintedValues, ReaderScalesTheRows) {
  const auto m = read_printed_matrix(std::string(PKM_PRINTED_VALUES), "K10");
  EXPECT_DOUBLE_EQ(m.values(2, 2), 4.2617e8);
  EXPECT_DOUBLE_EQ(m.half_unit(), 5000.0);
  EXPECT_THROW((void)read_printed_matrix(std::string(PKM_PRINTED_VALUES), "K99"), CaseError);
}

}  // namespace
}  // namespace pkm::casefile
