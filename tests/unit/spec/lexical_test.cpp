#include "nile/spec/lexer.hpp"
#include "nile/spec/lexical.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using nile::spec::token_kind;

std::vector<nile::spec::token> tokens(std::string_view text) {
    nile::spec::lexer lex(text);
    std::vector<nile::spec::token> out;
    for (auto t = lex.next();; t = lex.next()) {
        out.push_back(t);
        if (t.kind == token_kind::end) return out;
    }
}

TEST(Lexical, KeywordsMatchWholeWordsOnly) {
    const auto t = tokens("dim dim0 dims assoc as pairs_ sampler");
    ASSERT_EQ(t.size(), 8u);
    EXPECT_EQ(t[0].kind, token_kind::kw_dim);
    EXPECT_EQ(t[1].kind, token_kind::identifier);
    EXPECT_EQ(t[2].kind, token_kind::kw_dims);
    EXPECT_EQ(t[3].kind, token_kind::identifier);
    EXPECT_EQ(t[3].lex.text, "assoc");
    EXPECT_EQ(t[4].kind, token_kind::kw_as);
    EXPECT_EQ(t[5].kind, token_kind::identifier);
    EXPECT_EQ(t[6].kind, token_kind::kw_sampler);
}

TEST(Lexical, DigitsThenLettersAreTwoTokens) {
    const auto t = tokens("16abc");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].kind, token_kind::integer);
    EXPECT_EQ(t[0].lex.text, "16");
    EXPECT_EQ(t[1].kind, token_kind::identifier);
}

TEST(Lexical, PunctuationAndInvalidBytes) {
    const auto t = tokens("{}();,=..@.");
    const token_kind want[] = {token_kind::lbrace,    token_kind::rbrace,  token_kind::lparen, token_kind::rparen,
                               token_kind::semicolon, token_kind::comma,   token_kind::equals, token_kind::dotdot,
                               token_kind::invalid,   token_kind::invalid, token_kind::end};
    ASSERT_EQ(t.size(), std::size(want));
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i].kind, want[i]) << i;
}

TEST(Lexical, PositionsAreOneBasedBytesWithTabAsOneColumnAndCrlf) {
    const auto t = tokens("# comment\r\n\tdim  # x\r\n  7");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].lex.at, (nile::spec::location{2, 2}));
    EXPECT_EQ(t[1].lex.at, (nile::spec::location{3, 3}));
    EXPECT_EQ(t[2].lex.at, (nile::spec::location{3, 4}));
    EXPECT_EQ(nile::spec::locate("ab\ncd", 4), (nile::spec::location{2, 2}));
}

TEST(Lexical, SkipBlankStopsAtTheFirstTokenByte) {
    EXPECT_EQ(nile::spec::skip_blank("  # c\n\t x", 0), 8u);
    EXPECT_EQ(nile::spec::skip_blank("x", 0), 0u);
    EXPECT_EQ(nile::spec::skip_blank("# only a comment", 0), 16u);
}

TEST(Lexical, IntegersOverflowPastSixtyFourBits) {
    EXPECT_EQ(nile::spec::to_integer("18446744073709551615").value, ~std::uint64_t{0});
    EXPECT_FALSE(nile::spec::to_integer("18446744073709551615").overflow);
    EXPECT_TRUE(nile::spec::to_integer("18446744073709551616").overflow);
    EXPECT_TRUE(nile::spec::to_integer("99999999999999999999999").overflow);
    EXPECT_EQ(nile::spec::to_integer("007").value, 7u);
}

} // namespace
