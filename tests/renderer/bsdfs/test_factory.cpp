#include "renderer/bsdfs/catalog.h"
#include "renderer/bsdfs/factory.h"

#include <gtest/gtest.h>

using namespace wb;

TEST(BSDFFactory, CreatesEveryCatalogueEntryFromItsDefaults) {
    for (const auto& entry_ptr : bsdf_catalog()) {
        const BSDFCatalogEntry& entry = *entry_ptr;
        std::unique_ptr<BSDF> bsdf = create_bsdf(make_bsdf_node(entry.type));
        ASSERT_NE(bsdf, nullptr) << entry.type;
        EXPECT_FALSE(bsdf->to_string().empty());
        EXPECT_FALSE(entry.description.empty()) << entry.type;
        if (entry.zoo) {
            EXPECT_FALSE(entry.bug.empty()) << entry.type;
            EXPECT_TRUE(entry.caught_by == "chi2" || entry.caught_by == "consistency") << entry.type;
        }
    }
}

TEST(BSDFFactory, UnknownTypeIsAnInputErrorNamingIt) {
    SceneNode node;
    node.category = "bsdf";
    node.type = "velvet";
    node.props.set_location({"scene.xml", 12});
    try {
        create_bsdf(node);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("velvet"), std::string::npos);
        EXPECT_EQ(e.line(), 12);
    }
}

TEST(BSDFFactory, OutOfRangeReflectanceIsAnInputError) {
    EXPECT_THROW(create_bsdf(make_bsdf_node("diffuse", {{"reflectance", "1.5"}})), InputError);
    EXPECT_THROW(create_bsdf(make_bsdf_node("diffuse", {{"reflectance", "nan"}})), InputError);
    EXPECT_THROW(create_bsdf(make_bsdf_node("diffuse", {{"reflectance", "-0.1,0.5,0.5"}})), InputError);
}

TEST(BSDFFactory, ParsesCommandLineValues) {
    EXPECT_EQ(std::get<bool>(parse_param_value("true")), true);
    EXPECT_EQ(std::get<float>(parse_param_value("0.25")), 0.25f);
    EXPECT_TRUE(std::get<Color3f>(parse_param_value("0.1,0.2,0.3")).isApprox(Color3f(0.1f, 0.2f, 0.3f)));
    EXPECT_EQ(std::get<std::string>(parse_param_value("ggx")), "ggx");
}
