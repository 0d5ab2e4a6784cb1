// Cost of evaluating SZ and Sobol' values: nile's fast paths against the alternatives they were
// chosen over (implemented here only). Each batch is one pixel: 256 consecutive indices below a
// fixed high part, 8 dimensions each; the counter time_per_value is the amortised cost of one value.
#include "nile/core/bits.hpp"
#include "nile/core/gf2_matrix.hpp"
#include "nile/sequence/sobol.hpp"
#include "nile/sequence/sz.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <bit>
#include <cstdint>
#include <vector>

namespace {

constexpr int batch_dims = 8;
constexpr std::uint64_t batch_samples = 256;
constexpr std::uint64_t high_32 = 0x9c271d00u;           // a pixel's code in a 32-bit index
constexpr std::uint64_t high_64 = 0x3a5f9c271d4e2b00ull; // ... in a 64-bit index

void count_values(benchmark::State& state) {
    const auto values = static_cast<double>(batch_dims * batch_samples);
    state.counters["time_per_value"] =
        benchmark::Counter(values, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Eval>
void run_batches(benchmark::State& state, Eval eval) {
    const std::uint64_t high = state.range(0) == 64 ? high_64 : high_32;
    for (auto _ : state) {
        std::uint32_t acc = 0;
        for (int d = 0; d < batch_dims; ++d)
            for (std::uint64_t s = 0; s < batch_samples; ++s) acc ^= eval(high | s, d);
        benchmark::DoNotOptimize(acc);
    }
    count_values(state);
}

// --- SZ -------------------------------------------------------------------------------------

void sz_byte_tables(benchmark::State& state) {
    run_batches(state, [](std::uint64_t n, int d) { return nile::sz_sample(n, d); });
}

void sz_column_loop(benchmark::State& state) {
    run_batches(state, [](std::uint64_t n, int d) { return nile::gf2_apply_index(nile::sz_matrix(d), n); });
}

// Diagonal factoring (notes/elements.md §3.4): in the bit-reversed basis the leading 32×32 block
// is unit lower triangular and factors into steps x ^= (x & mask) << shift, one per sub-diagonal.
// The high 32 index columns are not triangular; they take the branch-free column loop.
struct shift_mask_program {
    std::vector<std::array<std::uint32_t, 2>> steps; // (mask, shift), applied last to first
    nile::gf2_matrix32 high;                         // index columns 32–63

    explicit shift_mask_program(const nile::gf2_matrix64& m) {
        // rows[p] bit q: output bit p depends on input bit q of x = reverse(n) (q <= p).
        std::array<std::uint32_t, 32> rows{};
        for (int p = 0; p < 32; ++p)
            for (int q = 0; q < 32; ++q)
                rows[static_cast<std::size_t>(p)] |= static_cast<std::uint32_t>(m.at(31 - p, 31 - q)) << q;
        for (int s = 1; s < 32; ++s) {
            std::uint32_t mask = 0;
            for (int q = 0; q + s < 32; ++q) {
                auto& row = rows[static_cast<std::size_t>(q + s)];
                if ((row >> q) & 1u) {
                    mask |= 1u << q;
                    row ^= rows[static_cast<std::size_t>(q)]; // rows below are already reduced
                }
            }
            if (mask) steps.push_back({mask, static_cast<std::uint32_t>(s)});
        }
        for (std::size_t j = 0; j < 32; ++j) high.columns[j] = m.columns[32 + j];
    }

    std::uint32_t low(std::uint64_t n) const noexcept {
        std::uint32_t x = nile::reverse_bits(static_cast<std::uint32_t>(n));
        for (auto it = steps.rbegin(); it != steps.rend(); ++it) x ^= (x & (*it)[0]) << (*it)[1];
        return x;
    }
    std::uint32_t operator()(std::uint64_t n) const noexcept { return low(n) ^ nile::gf2_apply_index(high, n >> 32); }
};

void sz_shift_mask(benchmark::State& state) {
    std::vector<shift_mask_program> programs;
    for (int d = 0; d < batch_dims; ++d) programs.emplace_back(nile::sz_matrix(d));
    for (int d = 0; d < batch_dims; ++d)
        for (std::uint64_t n : {std::uint64_t{0x12345678}, high_64 | 0x5a})
            if (programs[static_cast<std::size_t>(d)](n) != nile::sz_sample(n, d))
                state.SkipWithError("shift-mask program disagrees with the matrix");
    std::size_t steps = 0;
    for (const auto& p : programs) steps += p.steps.size();
    state.counters["steps_per_dim"] = static_cast<double>(steps) / batch_dims;
    if (state.range(0) == 32) // the program alone: the index has no high part
        run_batches(state, [&](std::uint64_t n, int d) { return programs[static_cast<std::size_t>(d)].low(n); });
    else
        run_batches(state, [&](std::uint64_t n, int d) { return programs[static_cast<std::size_t>(d)](n); });
}

// What a pixel handle could do if it cached each dimension's high part: one lookup per value.
void sz_cached_high_part(benchmark::State& state) {
    const std::uint64_t high = state.range(0) == 64 ? high_64 : high_32;
    std::array<std::array<std::uint32_t, batch_samples>, batch_dims> low{};
    for (int d = 0; d < batch_dims; ++d)
        for (std::uint64_t s = 0; s < batch_samples; ++s)
            low[static_cast<std::size_t>(d)][s] = nile::gf2_apply_index(nile::sz_matrix(d), s);
    for (auto _ : state) {
        std::uint32_t acc = 0;
        for (int d = 0; d < batch_dims; ++d) {
            const std::uint32_t h = nile::sz_sample(high, d);
            for (std::uint64_t s = 0; s < batch_samples; ++s) acc ^= h ^ low[static_cast<std::size_t>(d)][s];
        }
        benchmark::DoNotOptimize(acc);
    }
    count_values(state);
}

// --- Sobol' ---------------------------------------------------------------------------------

void sobol_byte_tables(benchmark::State& state) {
    run_batches(state, [](std::uint64_t n, int d) { return nile::sobol_sample(n, d); });
}

void sobol_column_loop(benchmark::State& state) {
    run_batches(state, [](std::uint64_t n, int d) { return nile::gf2_apply_index(nile::sobol_matrix(d), n); });
}

// sobol_sample's path beyond the tabled dimensions, measured on the same dimensions.
void sobol_set_bits(benchmark::State& state) {
    run_batches(state, [](std::uint64_t n, int d) {
        const auto& m = nile::sobol_matrix(d);
        std::uint32_t v = 0;
        for (; n != 0; n &= n - 1) v ^= m.columns[static_cast<std::size_t>(std::countr_zero(n))];
        return v;
    });
}

} // namespace

BENCHMARK(sz_byte_tables)->Arg(32)->Arg(64);
BENCHMARK(sz_column_loop)->Arg(32)->Arg(64);
BENCHMARK(sz_shift_mask)->Arg(32)->Arg(64);
BENCHMARK(sz_cached_high_part)->Arg(32)->Arg(64);
BENCHMARK(sobol_byte_tables)->Arg(32)->Arg(64);
BENCHMARK(sobol_column_loop)->Arg(32)->Arg(64);
BENCHMARK(sobol_set_bits)->Arg(32)->Arg(64);
