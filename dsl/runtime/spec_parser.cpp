// The Spirit X3 grammar of the spec language (dsl/nile.ebnf). Semantic actions feed the shared
// ast_builder in source order; an expectation point follows every token that commits to a rule,
// so a syntax error lands on the first token that fits no rule, as in the constexpr parser, and
// each point names what it expects (errors.hpp's rules) as the constexpr parser's does.
#include "nile/runtime/spec_parser.hpp"

#include "nile/element/catalogue.hpp"
#include "nile/spec/builder.hpp"
#include "nile/spec/check.hpp"
#include "nile/spec/lexical.hpp"

#include <boost/spirit/home/x3.hpp>

#include <cstddef>
#include <functional>

namespace nile::runtime {

namespace {

namespace x3 = boost::spirit::x3;
using iterator = std::string_view::const_iterator;

/// What the semantic actions share: the builder and the tokens a later action completes.
struct parse_state {
    std::string_view text;
    spec::ast_builder build;
    spec::lexeme key{};  // of the setting or parameter being read
    spec::lexeme role{}; // of the provider being read
    spec::target_kind target = spec::target_kind::dim;
    spec::lexeme first{};
    spec::lexeme second{};
    spec::location binding_at{};
    spec::rule expected = spec::rule::expected_sampler; // of the expectation point last reached

    // Tokens arrive in text order, so each location continues from the last one: one pass over
    // the text in all rather than one from its start per token. An earlier offset (should a rule
    // be retried) counts again from the start.
    std::size_t counted = 0;
    spec::location counted_at = spec::first_location;

    spec::lexeme lexeme_of(const boost::iterator_range<iterator>& r) {
        const auto offset = static_cast<std::size_t>(r.begin() - text.begin());
        if (offset < counted) {
            counted = 0;
            counted_at = spec::first_location;
        }
        for (; counted < offset; ++counted) spec::advance(counted_at, text[counted]);
        return {text.substr(offset, r.size()), counted_at};
    }
};

struct state_tag;

/// Thrown by the semantic action that opens an element nested too deep, so that the parse stops
/// there rather than recurse further (the builder holds the error).
struct nested_too_deep {};

parse_state& state(const auto& ctx) {
    return x3::get<state_tag>(ctx).get();
}
spec::lexeme token(const auto& ctx) {
    return state(ctx).lexeme_of(x3::_attr(ctx));
}

/// `p`, an expectation point that expects `r`: it records r before trying p, so that when p fails
/// (and the `>` before it throws) the last rule recorded is the one that failed.
template <class Parser>
auto need(spec::rule r, const Parser& p) {
    return x3::eps[([r](auto& ctx) { state(ctx).expected = r; })] >> p;
}

// Tokens. A word is read by maximal munch and is a keyword only if it equals one, so keywords
// match whole words (lexical.hpp).
const auto word = x3::raw[x3::lexeme[x3::char_("A-Za-z_") >> *x3::char_("A-Za-z0-9_")]];
const auto digits = x3::raw[x3::lexeme[+x3::char_("0-9")]];
const auto blank = x3::char_(" \t\r\n") | ('#' >> *(x3::char_ - '\n'));

auto keyword(std::string_view k) {
    return word[([k](auto& ctx) {
        const auto r = x3::_attr(ctx);
        x3::_pass(ctx) = std::string_view(&*r.begin(), r.size()) == k;
    })];
}

const x3::rule<struct ident_tag, spec::lexeme> ident = "identifier";
const auto ident_def = word[([](auto& ctx) {
    x3::_val(ctx) = token(ctx);
    x3::_pass(ctx) = !spec::is_keyword(x3::_val(ctx).text);
})];

const x3::rule<struct value_tag, spec::literal> value = "value";
const auto value_def = digits[([](auto& ctx) {
                           x3::_val(ctx) = {true, token(ctx)};
                       })] |
                       ident[([](auto& ctx) {
                           x3::_val(ctx) = {false, x3::_attr(ctx)};
                       })];

const auto kw_sampler = keyword("sampler");
const auto kw_dim = keyword("dim");
const auto kw_dims = keyword("dims");
const auto kw_pairs = keyword("pairs");
const auto kw_as = keyword("as");

auto start_target(spec::target_kind t) {
    return [t](auto& ctx) {
        state(ctx).target = t;
        state(ctx).binding_at = token(ctx).at;
    };
}
const auto set_first = [](auto& ctx) { state(ctx).first = token(ctx); };
const auto set_second = [](auto& ctx) { state(ctx).second = token(ctx); };
const auto set_range = [](auto& ctx) {
    if (state(ctx).target == spec::target_kind::dim) // `dims a..b`
        state(ctx).target = spec::target_kind::dims_range;
};

const x3::rule<struct setting_tag> setting = "setting";
const auto
    setting_def = ident[([](auto& ctx) { state(ctx).key = x3::_attr(ctx); })] >
                  need(spec::rule::expected_setting_value,
                       value[([](auto& ctx) { state(ctx).build.add_setting(state(ctx).key, x3::_attr(ctx)); })]) >
                  need(spec::rule::expected_semicolon_after_setting, x3::lit(';'));

const x3::rule<struct param_tag> param = "parameter";
const auto param_def = ident[([](auto& ctx) { state(ctx).key = x3::_attr(ctx); })] >
                       need(spec::rule::expected_equals_after_parameter, x3::lit('=')) >
                       need(spec::rule::expected_parameter_value,
                            value[([](auto& ctx) { state(ctx).build.add_param(state(ctx).key, x3::_attr(ctx)); })]);

const x3::rule<struct element_tag> element = "element";
const x3::rule<struct provider_tag> provider = "provider";

const auto element_def = ident[([](auto& ctx) {
                             parse_state& s = state(ctx);
                             if (!s.build.open_element(x3::_attr(ctx), s.role)) throw nested_too_deep{};
                         })] > -('(' > need(spec::rule::expected_parameter_name, param) >
                                 *(',' > need(spec::rule::expected_parameter_name, param)) >
                                 need(spec::rule::expected_comma_or_parenthesis, x3::lit(')'))) >
                         -('{' > *provider >
                           need(spec::rule::expected_role,
                                x3::lit('}'))) > x3::eps[([](auto& ctx) { state(ctx).build.close_element(); })];

const auto provider_def = ident[([](auto& ctx) { state(ctx).role = x3::_attr(ctx); })] >
                          need(spec::rule::expected_equals_after_role, x3::lit('=')) >
                          need(spec::rule::expected_element_name, element) >
                          need(spec::rule::expected_semicolon_after_provider, x3::lit(';'));

// `dims` starts as dim and becomes dims_pair or dims_range at its separator.
const auto first_dimension = need(spec::rule::expected_dimension, digits[set_first]);
const auto last_dimension = need(spec::rule::expected_last_dimension, digits[set_second]);
const auto target =
    x3::omit[(x3::raw[kw_dim][start_target(spec::target_kind::dim)] > first_dimension) |
             (x3::raw[kw_dims][start_target(spec::target_kind::dim)] > first_dimension >
              need(spec::rule::expected_comma_or_range, x3::omit[(x3::lit(',')[([](auto& ctx) {
                                                                      state(ctx).target = spec::target_kind::dims_pair;
                                                                  })] > last_dimension) |
                                                                 (x3::lit("..")[set_range] > last_dimension)])) |
             (x3::raw[kw_pairs][start_target(spec::target_kind::pairs_range)] > first_dimension >
              need(spec::rule::expected_range_after_pairs, x3::lit("..")) > last_dimension)];

const x3::rule<struct binding_tag> binding = "binding";
const auto binding_def = target[([](auto& ctx) {
                             parse_state& s = state(ctx);
                             s.role = {};
                             s.build.begin_binding(s.target, s.binding_at, s.first, s.second);
                         })] > need(spec::rule::expected_equals_after_dimensions, x3::lit('=')) >
                         need(spec::rule::expected_element_name, element) >
                         -(kw_as > need(spec::rule::expected_subspace_name,
                                        ident[([](auto& ctx) { state(ctx).build.subspace(x3::_attr(ctx)); })])) >
                         need(spec::rule::expected_semicolon_after_binding, x3::lit(';'));

const x3::rule<struct spec_tag> spec_rule = "spec";
const auto spec_rule_def = kw_sampler > need(spec::rule::expected_sampler_name,
                                             ident[([](auto& ctx) { state(ctx).build.sampler(x3::_attr(ctx)); })]) >
                           need(spec::rule::expected_brace_after_sampler_name, x3::lit('{')) > *(setting | binding) >
                           need(spec::rule::expected_statement, x3::lit('}')) >
                           need(spec::rule::expected_end_after_sampler, x3::eoi);

BOOST_SPIRIT_DEFINE(ident, value, setting, param, element, provider, binding, spec_rule)

} // namespace

spec::spec_ast parse_spec(std::string_view text) {
    spec::spec_ast ast;
    parse_state st{text, spec::ast_builder(ast)};
    iterator first = text.begin();
    std::size_t failed_at = 0;
    bool ok = false;
    try {
        ok = x3::phrase_parse(first, text.end(), x3::with<state_tag>(std::ref(st))[spec_rule], blank);
        failed_at = static_cast<std::size_t>(first - text.begin());
    } catch (const x3::expectation_failure<iterator>& e) {
        failed_at = static_cast<std::size_t>(e.where() - text.begin());
    } catch (const nested_too_deep&) {
        ast.err = st.build.overflow();
        return ast;
    }
    if (!ok) {
        // Since Boost 1.77 where() sits before the blanks that precede the offending token.
        ast.err = {spec::errc::syntax_error, spec::locate(text, spec::skip_blank(text, failed_at)), st.expected};
        return ast;
    }
    ast.err = st.build.overflow();
    if (ast.ok()) ast.err = spec::check<catalogue_rules>(ast);
    return ast;
}

} // namespace nile::runtime
