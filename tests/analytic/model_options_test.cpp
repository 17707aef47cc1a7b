// The consistent counterpart of a set of model options: the convention is kept, the paper's
// own readings of the actuation go back to the consistent model's, and the result validates.
#include <gtest/gtest.h>

#include "analytic/errors.hpp"
#include "analytic/model_options.hpp"

namespace pkm::analytic {
namespace {

TEST(ModelOptions, ConsistentCounterpartKeepsTheConventionAndDropsThePapersReadings) {
  ModelOptions paper;
  paper.reference_point = ReferencePoint::end_link_tip;
  paper.homogenisation = Homogenisation::multiply;
  paper.characteristic_length_m = 0.125;
  paper.section = LinkSection::table2_rounded;
  paper.units = UnitReading::millimetre_lengths;
  paper.actuation_combination = ActuationCombination::parallel;
  paper.drive_compliance_sign = DriveComplianceSign::omitted;
  paper.actuation_row_scaling = ActuationRowScaling::none;

  const ModelOptions c = consistent_counterpart(paper);
  EXPECT_EQ(c.model, ModelKind::consistent);
  EXPECT_EQ(c.reference_point, ReferencePoint::end_link_tip);
  EXPECT_EQ(c.homogenisation, Homogenisation::multiply);
  EXPECT_EQ(c.characteristic_length_m, 0.125);
  EXPECT_EQ(c.section, LinkSection::table2_rounded);
  EXPECT_EQ(c.units, UnitReading::millimetre_lengths);
  const ModelOptions d = default_options(ModelKind::consistent);
  EXPECT_EQ(c.actuation_combination, d.actuation_combination);
  EXPECT_EQ(c.drive_compliance_sign, d.drive_compliance_sign);
  EXPECT_EQ(c.actuation_row_scaling, d.actuation_row_scaling);
  EXPECT_NO_THROW(validate(c));
  // The paper's options with those readings changed are refused under model = consistent.
  ModelOptions wrong = paper;
  wrong.model = ModelKind::consistent;
  EXPECT_THROW(validate(wrong), OptionsError);
}

}  // namespace
}  // namespace pkm::analytic
