#include "validation/regress/command_template.h"

#include "renderer/core/log.h"

#include <gtest/gtest.h>

namespace wb::regress {
namespace {

TemplateValues values() {
    TemplateValues v;
    v.scene = "/tmp/my scenes/cbox.xml";
    v.out = "/tmp/out dir/o.exr";
    v.spp = 64;
    v.seed = 129;
    v.threads = 2;
    v.width = 48;
    v.height = 32;
    return v;
}

TEST(CommandTemplate, FillsEveryPlaceholderInsideItsWord) {
    const CommandTemplate t("render --spp {spp} --seed={seed} -t {threads} -r {width}x{height} -o {out} {scene}");
    const std::vector<std::string> argv = t.expand(values());
    const std::vector<std::string> expected{"render", "--spp", "64", "--seed=129", "-t", "2", "-r", "48x32",
                                            "-o", "/tmp/out dir/o.exr", "/tmp/my scenes/cbox.xml"};
    EXPECT_EQ(argv, expected);
}

TEST(CommandTemplate, QuotesAndEscapesAsAShellWould) {
    const CommandTemplate t(R"('/opt/my renderer/bin' "a b" c\ d '{{literal}}' -o {out})");
    const std::vector<std::string> argv = t.expand(values());
    ASSERT_EQ(argv.size(), 6u);
    EXPECT_EQ(argv[0], "/opt/my renderer/bin");
    EXPECT_EQ(argv[1], "a b");
    EXPECT_EQ(argv[2], "c d");
    EXPECT_EQ(argv[3], "{literal}");
    EXPECT_EQ(argv[5], "/tmp/out dir/o.exr");
}

TEST(CommandTemplate, RefusesBadTemplates) {
    EXPECT_THROW(CommandTemplate(""), InputError);
    EXPECT_THROW(CommandTemplate("render 'unbalanced -o {out}"), InputError);
    EXPECT_THROW(CommandTemplate("render {scene}"), InputError) << "no {out}";
    try {
        CommandTemplate("render --samples {samples} -o {out}");
        FAIL() << "unknown placeholder accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown placeholder '{samples}'"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(CommandTemplate("nori {scene}", false));
}

TEST(CommandTemplate, ShellLineReadsBackTheSameWords) {
    EXPECT_EQ(shell_line({"mitsuba", "-o", "/tmp/a b.exr", "it's"}), "mitsuba -o '/tmp/a b.exr' 'it'\\''s'");
    const CommandTemplate back(shell_line({"x", "/tmp/a b.exr", "it's", "{out}"}));
    EXPECT_EQ(back.expand(values())[2], "it's");
    EXPECT_EQ(back.expand(values())[1], "/tmp/a b.exr");
}

}  // namespace
}  // namespace wb::regress
