// The registry the spec checks see: the catalogue's elements (element/catalogue.hpp) with their
// declared and derived facts, and the settings and sequences.
#include "nile/element/catalogue.hpp"
#include "nile/spec/registry.hpp"

#include <boost/random/detail/sobol_table.hpp>
#include <gtest/gtest.h>

namespace {

using namespace nile::spec;

const element_info& get(std::string_view name) {
    const element_info* e = nile::catalogue_rules::find_element(name);
    EXPECT_NE(e, nullptr) << name;
    return *e;
}

TEST(Registry, HoldsTheDesignCatalogue) {
    for (std::string_view n :
         {"raw", "start1", "start", "jg", "cmj", "bn", "whitenet", "triangle", "disc", "o2", "sobol2"})
        get(n);
    EXPECT_EQ(std::size(nile::catalogue_rules::elements), 11u);
}

TEST(Registry, BindingKindsAndBases) {
    EXPECT_EQ(get("o2").binding, binds::both);
    // From the types: o2 reads base-4 digits (16 of V's), and the 1D elements sample no square.
    EXPECT_EQ(get("o2").base, 4);
    EXPECT_EQ(get("o2").digits, 16);
    EXPECT_FALSE(get("raw").square);
    EXPECT_FALSE(get("start1").square);
    EXPECT_TRUE(get("o2").square);
    for (std::string_view n : {"raw", "start1"}) {
        EXPECT_EQ(get(n).base, 2) << n;
        EXPECT_EQ(get(n).digits, 32) << n;
    }
    for (std::string_view n : {"start", "jg", "cmj", "bn", "whitenet", "triangle", "disc"}) {
        EXPECT_EQ(get(n).binding, binds::dim) << n;
        EXPECT_EQ(get(n).base, 4) << n;
        EXPECT_EQ(get(n).digits, 16) << n;
    }
}

TEST(Registry, ProviderRoles) {
    EXPECT_TRUE(get("jg").accepts(role::order));
    EXPECT_FALSE(get("jg").accepts(role::sequence));
    EXPECT_TRUE(get("jg").accepts(role::jitter));
    for (role r : {role::order, role::sequence, role::jitter}) EXPECT_TRUE(get("cmj").accepts(r));
    EXPECT_TRUE(get("bn").accepts(role::jitter));
    EXPECT_FALSE(get("bn").accepts(role::order));
    EXPECT_EQ(get("start").role_mask, 0);
    EXPECT_FALSE(get("o2").static_order);
    EXPECT_FALSE(get("sobol2").static_order);
    // A mapped element is no digit map (its samples leave the square), so it provides for no host.
    EXPECT_FALSE(get("triangle").static_order);
    EXPECT_FALSE(get("disc").square);
    EXPECT_TRUE(get("jg").static_order);
    EXPECT_EQ(find_role("sequence"), role::sequence);
    EXPECT_FALSE(find_role("shuffle"));
}

TEST(Registry, ParametersWithDefaultsAndRanges) {
    const element_info& bn = get("bn");
    ASSERT_EQ(bn.param_count, 1);
    EXPECT_EQ(bn.params[0].name, "resolution");
    EXPECT_EQ(bn.params[0].fallback, 16u);
    EXPECT_EQ(bn.params[0].type, value_type::power_of_four);
    const element_info& wn = get("whitenet");
    ASSERT_EQ(wn.param_count, 2);
    EXPECT_TRUE(wn.params[0].defaults_to_spp);
    EXPECT_EQ(wn.params[1].name, "seed");
    EXPECT_EQ(get("o2").params[0].name, "seed");
    EXPECT_EQ(find_by_name(settings, "spp")->fallback, 16u);
    EXPECT_EQ(find_by_name(settings, "spp")->max, std::uint64_t{1} << 20);
    EXPECT_EQ(find_by_name(sequences, "sz")->dimensions, 256u);
    EXPECT_EQ(find_by_name(sequences, "sobol")->dimensions,
              std::uint64_t{boost::random::detail::qrng_tables::sobol::max_dimension}); // a copy: no ODR use
}

} // namespace
