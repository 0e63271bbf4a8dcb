#include "util/json_fields.h"

#include <gtest/gtest.h>

#include "util/error.h"

namespace pcmdm {
namespace {

struct Sizes {
  int width = 8;
  int depth = 2;
};

TEST(JsonFields, AbsentKeysKeepTheDefaultAndPresentOnesAreRead) {
  Sizes s;
  read_positive_int_fields<Sizes>(nlohmann::json{{"depth", 6}}, s, {{"width", &Sizes::width}, {"depth", &Sizes::depth}},
                                  "cfg.json", "model");
  EXPECT_EQ(s.width, 8);
  EXPECT_EQ(s.depth, 6);
  EXPECT_DOUBLE_EQ(unit_fraction_field(nlohmann::json::object(), "dropout", 0.1, "cfg.json", "model"), 0.1);
  EXPECT_DOUBLE_EQ(unit_fraction_field(nlohmann::json{{"dropout", 0}}, "dropout", 0.1, "cfg.json", "model"), 0.0);
}

TEST(JsonFields, OutOfRangeValuesAreBadInputNamingTheField) {
  for (const nlohmann::json& bad : {nlohmann::json(0), nlohmann::json(-3), nlohmann::json(1'000'000),
                                    nlohmann::json(int64_t(1) << 40), nlohmann::json(2.5), nlohmann::json("8")}) {
    try {
      positive_int_field(nlohmann::json{{"width", bad}}, "width", 8, "cfg.json", "model");
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_NE(std::string(e.what()).find("model \"width\" must be a positive integer"), std::string::npos)
          << e.what();
    }
  }
  for (const nlohmann::json& bad : {nlohmann::json(1.0), nlohmann::json(-0.1), nlohmann::json("0.1"), nlohmann::json()})
    EXPECT_THROW(unit_fraction_field(nlohmann::json{{"dropout", bad}}, "dropout", 0.1, "cfg.json", "model"), Error)
        << bad.dump();
}

}  // namespace
}  // namespace pcmdm
