// The Spirit X3 grammar of the spec language (dsl/nile.ebnf). Semantic actions feed the shared
// ast_builder in source order; an expectation point follows every token that commits to a rule,
// so a syntax error lands on the first token that fits no rule, as in the constexpr parser.
#include "nile/runtime/spec_parser.hpp"

#include "nile/element/catalogue_order.hpp"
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

parse_state& state(const auto& ctx) { return x3::get<state_tag>(ctx).get(); }
spec::lexeme token(const auto& ctx) { return state(ctx).lexeme_of(x3::_attr(ctx)); }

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
const auto value_def = digits[([](auto& ctx) { x3::_val(ctx) = {true, token(ctx)}; })] |
                       ident[([](auto& ctx) { x3::_val(ctx) = {false, x3::_attr(ctx)}; })];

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
const auto setting_def = ident[([](auto& ctx) { state(ctx).key = x3::_attr(ctx); })] >
                         value[([](auto& ctx) { state(ctx).build.add_setting(state(ctx).key, x3::_attr(ctx)); })] >
                         ';';

const x3::rule<struct param_tag> param = "parameter";
const auto param_def = ident[([](auto& ctx) { state(ctx).key = x3::_attr(ctx); })] > '=' >
                       value[([](auto& ctx) { state(ctx).build.add_param(state(ctx).key, x3::_attr(ctx)); })];

const x3::rule<struct element_tag> element = "element";
const x3::rule<struct provider_tag> provider = "provider";

const auto element_def =
    ident[([](auto& ctx) {
        parse_state& s = state(ctx);
        if (!s.build.open_element(x3::_attr(ctx), s.role)) throw nested_too_deep{};
    })] >
    -('(' > param > *(',' > param) > ')') > -('{' > *provider > '}') >
    x3::eps[([](auto& ctx) { state(ctx).build.close_element(); })];

const auto provider_def = ident[([](auto& ctx) { state(ctx).role = x3::_attr(ctx); })] > '=' > element > ';';

// `dims` starts as dim and becomes dims_pair or dims_range at its separator.
const auto target = x3::omit[(x3::raw[kw_dim][start_target(spec::target_kind::dim)] > digits[set_first]) |
                    (x3::raw[kw_dims][start_target(spec::target_kind::dim)] > digits[set_first] >
                     x3::omit[(x3::lit(',')[([](auto& ctx) { state(ctx).target = spec::target_kind::dims_pair; })] >
                       digits[set_second]) |
                      (x3::lit("..")[set_range] > digits[set_second])]) |
                    (x3::raw[kw_pairs][start_target(spec::target_kind::pairs_range)] > digits[set_first] > ".." >
                     digits[set_second])];

const x3::rule<struct binding_tag> binding = "binding";
const auto binding_def =
    target[([](auto& ctx) {
        parse_state& s = state(ctx);
        s.role = {};
        s.build.begin_binding(s.target, s.binding_at, s.first, s.second);
    })] >
    '=' > element > -(kw_as > ident[([](auto& ctx) { state(ctx).build.subspace(x3::_attr(ctx)); })]) > ';';

const x3::rule<struct spec_tag> spec_rule = "spec";
const auto spec_rule_def = kw_sampler >
                           ident[([](auto& ctx) { state(ctx).build.sampler(x3::_attr(ctx)); })] > '{' >
                           *(setting | binding) > '}' > x3::eoi;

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
        ast.err = {spec::errc::syntax_error, spec::locate(text, spec::skip_blank(text, failed_at))};
        return ast;
    }
    ast.err = st.build.overflow();
    if (ast.ok())
        ast.err = spec::check<catalogue_order>(ast);
    return ast;
}

} // namespace nile::runtime
