// The restart record of the boundary fixes and the conversion rules of the
// per-atom contact histories (annulus_restart_layout.h): the record written
// reads back; records of formats 1 and 2 (written by earlier versions of the
// plugin) read; a history converts only between the same models, is dropped
// by a model without one and starts from none when the file kept none.
#include "annulus_restart_layout.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

using namespace annulus;

namespace {

const std::vector<std::string> kKinds = {"normal",  "damping",  "tangential",
                                         "rolling", "twisting", "heat"};
const std::vector<std::string> kKnownNames = {
    "none", "hooke", "coeff_restitution", "linear_nohistory", "linear_history", "mindlin"};

// A Hooke model with the given tangential model and its history size.
HistoryLayout hooke_layout(const std::string &tangential, int tangential_size)
{
  HistoryLayout layout;
  layout.sub_models = {{"hooke", 0, 0},
                       {"coeff_restitution", 0, 0},
                       {tangential, tangential_size, 0},
                       {"none", 0, tangential_size},
                       {"none", 0, tangential_size},
                       {"none", 0, tangential_size}};
  layout.memory_slot = tangential_size;
  layout.size_block = tangential_size + 7;
  return layout;
}

TEST(RestartLayout, RecordReadsBack)
{
  RestartRecord record;
  record.tallies = {{1.5, 0.25}, {-2.0, 3.0}};
  record.layout = hooke_layout("linear_history", 3);
  record.fingerprint = text_fingerprint("hooke 1e5 0.5");
  record.extras = {0.125};
  const std::vector<double> values = write_restart_record(record);
  EXPECT_EQ(values[0], -static_cast<double>(kRestartFormat));
  const RestartRecord read = read_restart_record(values.data(), 1, kKnownNames);
  EXPECT_EQ(read.format, kRestartFormat);
  EXPECT_EQ(read.tallies, record.tallies);
  EXPECT_EQ(read.layout.size_block, 10);
  EXPECT_EQ(read.layout.memory_slot, 3);
  ASSERT_EQ(read.layout.sub_models.size(), 6u);
  for (size_t k = 0; k < 6; k++) {
    EXPECT_EQ(read.layout.sub_models[k].name, record.layout.sub_models[k].name);
    EXPECT_EQ(read.layout.sub_models[k].size, record.layout.sub_models[k].size);
    EXPECT_EQ(read.layout.sub_models[k].index, record.layout.sub_models[k].index);
  }
  EXPECT_EQ(read.fingerprint, record.fingerprint);
  EXPECT_EQ(read.extras, record.extras);
  // A name the reader does not know.
  EXPECT_EQ(read_restart_record(values.data(), 1, {"none"}).layout.sub_models[2].name, "unknown");
}

TEST(RestartLayout, ReadsFormatsOneAndTwo)
{
  // Format 2: names coded by their index in the list frozen with it
  // (1 hooke, 4 coeff_restitution, 6 linear_history, 0 none).
  const std::vector<double> format2 = {-2.0, 1.0, 1.5, 0.25, 10.0, 3.0, 6.0, 1.0,  0.0,
                                       0.0,  4.0, 0.0, 0.0,  6.0,  3.0, 0.0, 0.0,  0.0,
                                       3.0,  0.0, 0.0, 3.0,  0.0,  0.0, 3.0, 42.0, 0.125};
  const RestartRecord two = read_restart_record(format2.data(), 1, {});
  EXPECT_EQ(two.format, 2);
  EXPECT_EQ(two.layout.sub_models[0].name, "hooke");
  EXPECT_EQ(two.layout.sub_models[1].name, "coeff_restitution");
  EXPECT_EQ(two.layout.sub_models[2].name, "linear_history");
  EXPECT_EQ(two.layout.sub_models[3].name, "none");
  EXPECT_EQ(two.fingerprint, 42.0);
  EXPECT_EQ(two.extras, std::vector<double>{0.125});
  // It converts into the same model as written today.
  EXPECT_TRUE(
      plan_history_conversion(two.layout, hooke_layout("linear_history", 3), kKinds).same_layout);

  // Format 1: the number of surfaces first, no layout.
  const std::vector<double> format1 = {2.0, 1.0, 0.5, 2.0, 0.75, 0.125};
  const RestartRecord one = read_restart_record(format1.data(), 1, {});
  EXPECT_EQ(one.format, 1);
  EXPECT_EQ(one.tallies, (std::vector<std::array<double, 2>>{{1.0, 0.5}, {2.0, 0.75}}));
  EXPECT_EQ(one.extras, std::vector<double>{0.125});

  const std::vector<double> format7 = {-7.0, 1.0};
  try {
    read_restart_record(format7.data(), 0, {});
    FAIL() << "format 7 was read";
  } catch (std::runtime_error &e) {
    EXPECT_EQ(std::string(e.what()), "the restart file's record of this fix has format 7, this "
                                     "version of the plugin reads formats 1 to 3");
  }
}

TEST(RestartLayout, ConversionRules)
{
  const HistoryLayout history = hooke_layout("linear_history", 3);
  const HistoryLayout none = hooke_layout("linear_nohistory", 0);
  // The same model: copied slot for slot, the forces may apply.
  const HistoryConversion same = plan_history_conversion(history, history, kKinds);
  EXPECT_TRUE(same.same_layout);
  EXPECT_EQ(same.copies, (std::vector<std::array<int, 3>>{{0, 0, 3}}));
  // No history here: the file's is dropped.
  const HistoryConversion dropped = plan_history_conversion(history, none, kKinds);
  EXPECT_FALSE(dropped.same_layout);
  EXPECT_TRUE(dropped.copies.empty());
  EXPECT_EQ(dropped.size_block, 10);
  EXPECT_EQ(dropped.memory_slot, 3);
  // None in the file: starts from none.
  const HistoryConversion fresh = plan_history_conversion(none, history, kKinds);
  EXPECT_FALSE(fresh.same_layout);
  EXPECT_TRUE(fresh.copies.empty());
  // Two models that both keep one.
  try {
    plan_history_conversion(history, hooke_layout("mindlin", 3), kKinds);
    FAIL() << "linear_history converted into mindlin";
  } catch (std::runtime_error &e) {
    EXPECT_NE(std::string(e.what()).find("the restart file holds the per-grain contact history of "
                                         "tangential model linear_history (3 values per grain "
                                         "and surface), which tangential model mindlin of this "
                                         "fix (3 values) cannot use"),
              std::string::npos)
        << e.what();
  }
  // A history at another index is moved there.
  HistoryLayout shifted = history;
  shifted.sub_models[2].index = 2;
  shifted.size_block = 12;
  shifted.memory_slot = 5;
  const HistoryConversion moved = plan_history_conversion(shifted, history, kKinds);
  EXPECT_FALSE(moved.same_layout);
  EXPECT_EQ(moved.copies, (std::vector<std::array<int, 3>>{{2, 0, 3}}));
}

TEST(RestartLayout, BlocksConvert)
{
  // The file's block: 2 unrelated, 3 history, damping prefactor, 6 forces.
  HistoryConversion conversion;
  conversion.size_block = 12;
  conversion.memory_slot = 5;
  conversion.copies = {{2, 0, 3}};
  const std::vector<double> from = {-1, -1, 1, 2, 3, 0.5, 10, 11, 12, 13, 14, 15};
  std::vector<double> to(10, 0.0);
  convert_history_block(conversion, from.data(), to.data(), 3, 6, false);
  EXPECT_EQ(to, (std::vector<double>{1, 2, 3, 0.5, 0, 0, 0, 0, 0, 0}));
  convert_history_block(conversion, from.data(), to.data(), 3, 6, true);
  EXPECT_EQ(to, (std::vector<double>{1, 2, 3, 0.5, 10, 11, 12, 13, 14, 15}));
  EXPECT_EQ(restart_block_count(conversion, 2, 11), 1 + 24 + 11);

  // Format 1: the model's history and the prefactor, no forces or state.
  const HistoryConversion first = first_format_conversion(3);
  EXPECT_TRUE(first.first_format);
  EXPECT_EQ(restart_block_count(first, 2, 11), 1 + 8);
  std::vector<double> old_to(10, 0.0);
  convert_history_block(first, from.data() + 2, old_to.data(), 3, 6, false);
  EXPECT_EQ(old_to, (std::vector<double>{1, 2, 3, 0.5, 0, 0, 0, 0, 0, 0}));
}

}    // namespace
