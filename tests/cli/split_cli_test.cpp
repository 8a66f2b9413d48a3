// `ov9d split` as a user runs it, on the dataset of the split tests (tests/shard/
// splits_test_dataset.h): the file, the summary table, the absent categories, and errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/temp_dir.h"
#include "ov9d/shard/splits.h"
#include "run_cli.h"
#include "shard/splits_test_dataset.h"

namespace ov9d::test {
namespace {

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

TEST(SplitCli, WritesTheSplitsAndReportsAbsentCategories) {
    TempDir dir;
    const std::string dataset = dir / "dataset";
    split_test::write_test_dataset(dataset, split_test::split_test_dataset());
    const std::string out = dir / "splits.json";

    const CliResult r = run_ov9d("split --dataset " + quoted(dataset) + " --out " + quoted(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Splits splits = read_splits_json(out);
    EXPECT_EQ(splits.unseen_instances.size(), 4u);
    EXPECT_EQ(splits.counts[int(Split::UnseenCategory)].images, 125);
    EXPECT_EQ(r.out.rfind("split                      images  instances\n"
                          "train                         545         45\n"
                          "test_unseen_category          125          7\n"
                          "test_unseen_instance          240          4\n"
                          "test_unseen_view             2145         45\n"
                          "held out: 4 instances (2 of each known category with more than 20), "
                          "up to 50 views of each other known instance; seed 0\n",
                          0),
              0u)
        << r.out;
    EXPECT_NE(r.out.find("\nnot in the dataset: bowl, bumbag, dumpling, facial_cream, handbag, "
                         "litchi, pineapple, teddy_bear, toy_truck\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\nshort of views: 1 instance has fewer than 50 held-out views (too "
                         "few images; each keeps one in train): obj 49\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("splits: " + out + "\n"), std::string::npos) << r.out;

    // The options reach the file; '' asks for no unseen category.
    const std::string custom = dir / "custom.json";
    const CliResult c = run_ov9d("split --dataset " + quoted(dataset) + " --out " + quoted(custom) +
                                 " --test-categories '' --seed 3 --min-instances 21 "
                                 "--instances-per-category 1 --views-per-instance 5");
    ASSERT_EQ(c.exit_code, 0) << c.err;
    const Splits s = read_splits_json(custom);
    EXPECT_TRUE(s.settings.test_categories.empty());
    EXPECT_EQ(s.settings.seed, 3u);
    EXPECT_EQ(s.settings.views_per_instance, 5);
    ASSERT_EQ(s.unseen_instances.size(), 1u);
    EXPECT_EQ(s.unseen_instances[0].category, "cup");
    EXPECT_EQ(s.counts[int(Split::UnseenCategory)].images, 0);
    EXPECT_EQ(c.out.find("not in the dataset"), std::string::npos) << c.out;
}

TEST(SplitCli, BadDatasetIsOneErrorLine) {
    const CliResult r = run_ov9d("split --dataset /nonexistent/ds --out /tmp/never.json");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "error: /nonexistent/ds: does not exist\n");
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(std::filesystem::exists("/tmp/never.json"));

    TempDir dir;
    write_text(dir / "empty/readme.txt", "no scenes here");
    const CliResult e =
        run_ov9d("split --dataset " + quoted(dir / "empty") + " --out " + quoted(dir / "s.json"));
    EXPECT_EQ(e.exit_code, 1);
    EXPECT_EQ(e.err.rfind("error: " + dir / "empty" + ": not a BOP dataset", 0), 0u) << e.err;

    EXPECT_NE(run_ov9d("split --out x.json").exit_code, 0);  // --dataset is required
}

TEST(SplitCli, HelpHasExamples) {
    const CliResult h = run_ov9d("split --help");
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_NE(h.out.find("Examples:\n  ov9d split --dataset /tmp/oo3d9d_single --out "
                         "/tmp/splits.json\n"),
              std::string::npos)
        << h.out;
    EXPECT_NE(h.out.find("--views-per-instance"), std::string::npos);
}

}  // namespace
}  // namespace ov9d::test
