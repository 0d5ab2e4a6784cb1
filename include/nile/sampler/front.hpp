// The front both samplers share (DESIGN §7): the pixel and sample handles, every get with its
// checks and messages, the film and the padded dimensions past the spec (padded.hpp), written
// once; and the typed sampler's batch path (sample_batch: many samples of a subspace at once). A
// sampler (the typed one, sampler.hpp, or the dynamic one, dynamic_sampler.hpp) derives from
// sampler_front<itself> and supplies only how to locate and evaluate a subspace:
//
//   static constexpr bool typed;                      // whether get<"name">() is offered
//   static constexpr std::size_t cached_dimensions;   // the SZ dimensions a pixel handle keeps
//   const sampler_plan& compiled_plan() const;        // its spec's plan (plan.hpp)
//   pixel_values<cached_dimensions> values_of(const zindex::pixel_key&) const;
//   any_value evaluate(int binding, std::size_t element, const pixel_values<…>&, const sample_position&) const;
//   template <int Binding> auto evaluate(std::size_t element, …) const; // typed samplers only
//   Impl with_seed(std::uint64_t seed) const;          // the same sampler under another seed
//
// and a typed sampler also `static constexpr const sampler_plan& plan` and `static constexpr bool
// valid_spec` (false where its spec's error has been reported: no name is checked against it).
//
// Lifetimes, the same for both samplers: a pixel handle refers to its sampler, which must outlive
// it. A sample taken from a named pixel handle (`auto px = smp.pixel(x, y); auto s = px.sample(i);`)
// refers to that pixel handle, which must outlive the sample: so it stays small (40 bytes), the
// size of a sample's own state. A sample of a temporary pixel handle (`smp.pixel(x, y).sample(i)`)
// holds a copy of that pixel handle, so the chained form never dangles.
#pragma once

#include "nile/core/device.hpp"
#include "nile/element/value.hpp"
#include "nile/pixel/image.hpp"
#include "nile/pixel/zindex.hpp"
#include "nile/sampler/name_diagnostic.hpp"
#include "nile/sampler/padded.hpp"
#include "nile/sampler/plan.hpp"
#include "nile/sampler/sampler_core.hpp"
#include "nile/sampler/subspace.hpp"
#include "nile/spec/fixed_string.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace nile {

using spec::fixed_string;

template <class Sampler>
class pixel_handle;
template <class Sampler, class Pixel>
class sample_handle;
template <class Sampler>
class sample_batch;

namespace detail {

/// Instantiated when get<"name">() is asked of a sampler whose spec is read at run time.
template <class Sampler>
struct names_known_only_at_run_time {
    static_assert(Sampler::typed, "nile: get<\"name\">() needs a typed sampler (nile::sampler<spec>); a "
                                  "dynamic sampler's subspaces are named at run time: get(\"name\")");
    static constexpr bool reported = true;
};

/// Instantiated for each fill's output range: the assertion says what it must be.
template <class Value, class Out>
struct fill_output {
    static_assert(std::is_convertible_v<Out&&, std::span<Value>>,
                  "nile: fill<\"name\">'s out must be a contiguous range of the subspace's value type, what "
                  "get<\"name\">() returns (e.g. a std::vector or std::span of it)");
    static constexpr bool checked = true;
};

/// Whether the typed sampler's binding `binding` is an array subspace: read from its plan in a
/// constexpr call, which device code may make, where reading the plan (host data) in its own body
/// draws nvcc's warning.
template <class Sampler>
constexpr bool is_array_binding(int binding) noexcept {
    return Sampler::plan.bindings[binding].array;
}

[[noreturn]] inline void throw_index_past_array(std::string_view name, std::size_t index, std::size_t count) {
    throw std::out_of_range("nile: index " + std::to_string(index) + " of the " + std::to_string(count) +
                            "-element subspace array '" + std::string{name} + "'");
}

} // namespace detail

template <class Impl>
class sampler_front {
public:
    NILE_HOST_DEVICE std::uint32_t spp() const noexcept { return core_.indexer().spp(); }
    NILE_HOST_DEVICE std::uint64_t seed() const noexcept { return core_.seed(); }
    NILE_HOST_DEVICE const nile::image& frame() const noexcept { return core_.indexer().frame(); }

    /// The sampler of frame f of an animation: the same spec, image and spp under the seed
    /// frame_seed(seed(), f) (core/hash.hpp), so frame 0 is this sampler and frames decorrelate.
    Impl with_frame(std::uint64_t f) const { return impl().with_seed(frame_seed(seed(), f)); }

    /// Pixel (x, y) of any integer types; std::out_of_range outside the image (on the device: a
    /// precondition, docs/GPU.md).
    template <image_integer X, image_integer Y>
    NILE_HOST_DEVICE pixel_handle<Impl> pixel(X x, Y y) const {
        const pixel_position p = frame().checked_pixel(x, y);
        return {*this, core_.indexer().pixel(p.x, p.y)};
    }

protected:
    explicit sampler_front(const sampler_core& core) noexcept : core_{core} {}
    NILE_HOST_DEVICE const sampler_core& core() const noexcept { return core_; }

private:
    friend pixel_handle<Impl>;
    template <class, class>
    friend class sample_handle;
    friend sample_batch<Impl>;

    // What the handles ask of the sampler (the members listed above), through its front, which the
    // sampler lets in (templates, as the front is instantiated before the sampler is complete).
    NILE_HOST_DEVICE const Impl& impl() const noexcept { return static_cast<const Impl&>(*this); }
    const sampler_plan& plan() const noexcept { return impl().compiled_plan(); }
    template <class Key>
    NILE_HOST_DEVICE auto values_of(const Key& key) const {
        return impl().values_of(key);
    }
    template <int Binding, class Values>
    NILE_HOST_DEVICE auto evaluate(std::size_t element, const Values& values, const sample_position& at) const {
        return impl().template evaluate<Binding>(element, values, at);
    }
    template <class Values>
    any_value evaluate(int binding, std::size_t element, const Values& values, const sample_position& at) const {
        return impl().evaluate(binding, element, values, at);
    }
    template <int Binding, class Values, class Value>
    void fill(std::size_t element, const Values& values, std::span<const sample_position> at, Value* out) const {
        impl().template fill<Binding>(element, values, at, out);
    }

    /// The subspace called `name`, checked to be an array (`indexed`) or not; the messages of a
    /// get by a name chosen at run time.
    subspace_location locate(std::string_view name, bool indexed) const {
        const subspace_location at = find_subspace(plan(), name);
        if (!at.found()) throw std::invalid_argument("nile: the spec defines no subspace '" + std::string{name} + "'");
        const bool array = plan().bindings[at.binding].array;
        if (array && !indexed)
            throw std::invalid_argument("nile: subspace '" + std::string{name} + "' is an array: pass an index");
        if (!array && indexed)
            throw std::invalid_argument("nile: subspace '" + std::string{name} + "' is not an array");
        return at;
    }

    sampler_core core_;
};

/// The samples of one pixel: its part of the Z-index and its sequence values (DESIGN §7).
template <class Sampler>
class pixel_handle {
public:
    /// Sample s, referring to this pixel handle, which must outlive it.
    NILE_HOST_DEVICE sample_handle<Sampler, const pixel_handle*> sample(std::uint64_t s) const& {
        return {this, position(s)};
    }
    /// Sample s of a temporary pixel handle, holding a copy of it.
    NILE_HOST_DEVICE sample_handle<Sampler, pixel_handle> sample(std::uint64_t s) const&& {
        return {*this, position(s)};
    }

    /// Samples first .. first + count - 1 (count <= sample_batch::capacity) as one batch, which
    /// refers to this pixel handle (which must outlive it); std::out_of_range where sample() would
    /// throw for one of them, std::length_error for a count past the capacity.
    sample_batch<Sampler> batch(std::uint64_t first, std::size_t count) const& { return {*this, first, count}; }
    /// A batch of a temporary pixel handle would dangle: name the pixel handle first.
    sample_batch<Sampler> batch(std::uint64_t first, std::size_t count) const&& = delete;

    /// Samples first, first + 1, ... of the scalar subspace Name (typed samplers) into out, a
    /// contiguous range of its value type: the batch path for one subspace, a batch at a time.
    template <fixed_string Name, class Out>
    void fill(std::uint64_t first, Out&& out) const {
        constexpr subspace_location at = named_sample::template located<Name>();
        if constexpr (at.found()) {
            static_assert(!detail::is_array_binding<Sampler>(at.binding),
                          "nile: this subspace is an array: use fill<\"name\">(index, first, out)");
            using value = decltype(std::declval<const named_sample&>().template get<Name>());
            static_assert(detail::fill_output<value, Out>::checked);
            for_each_batch(first, std::span<value>{out}, [](const auto& b, auto part) { b.template fill<Name>(part); });
        }
    }

    /// Samples first, first + 1, ... of element `index` of the array subspace Name into out.
    template <fixed_string Name, class Out>
    void fill(std::size_t index, std::uint64_t first, Out&& out) const {
        constexpr subspace_location at = named_sample::template located<Name>();
        if constexpr (at.found()) {
            static_assert(detail::is_array_binding<Sampler>(at.binding),
                          "nile: this subspace is not an array: use fill<\"name\">(first, out) without an index");
            using value = decltype(std::declval<const named_sample&>().template get<Name>(index));
            static_assert(detail::fill_output<value, Out>::checked);
            for_each_batch(first, std::span<value>{out},
                           [index](const auto& b, auto part) { b.template fill<Name>(index, part); });
        }
    }

    /// The film positions of samples first, first + 1, ... into out.
    void fill_film(std::uint64_t first, std::span<value2> out) const {
        for_each_batch(first, out, [](const auto& b, auto part) { b.fill_film(part); });
    }

private:
    friend sampler_front<Sampler>;
    template <class, class>
    friend class sample_handle;
    friend sample_batch<Sampler>;

    NILE_HOST_DEVICE pixel_handle(const sampler_front<Sampler>& sampler, zindex::pixel_key key)
        : sampler_{&sampler},
          key_{key},
          film_key_{sampler.core_.first_pass_film_key(key)},
          values_{sampler.values_of(key)} {}

    using named_sample = sample_handle<Sampler, const pixel_handle*>;

    /// fill(batch, its part of out) for out's samples from `first`, a batch at a time.
    template <class Value, class Fill>
    void for_each_batch(std::uint64_t first, std::span<Value> out, Fill fill) const {
        constexpr std::size_t most = sample_batch<Sampler>::capacity;
        for (std::size_t done = 0; done < out.size(); done += most) {
            const std::size_t n = out.size() - done < most ? out.size() - done : most;
            fill(batch(first + done, n), out.subspan(done, n));
        }
    }

    NILE_HOST_DEVICE sample_position position(std::uint64_t s) const { return sampler_->core_.position(key_, s); }

    const sampler_front<Sampler>* sampler_;
    zindex::pixel_key key_;
    std::uint64_t film_key_; // the film net's key in the pixel's first pass
    pixel_values<Sampler::cached_dimensions> values_;
};

/// One sample: its composite index, shared by every subspace. `Pixel` is how it reaches its
/// pixel handle: `const pixel_handle<Sampler>*` (it refers to one) or the handle itself.
template <class Sampler, class Pixel>
class sample_handle {
public:
    /// Position inside the pixel, [0, 1)².
    NILE_HOST_DEVICE value2 film() const noexcept { return front().core_.film(at_, pixel().film_key_); }

    NILE_HOST_DEVICE std::uint64_t index() const noexcept { return at_.n; }

    /// A scalar subspace by name (typed samplers): its value type is the element's.
    template <fixed_string Name>
    NILE_HOST_DEVICE auto get() const {
        constexpr subspace_location at = located<Name>();
        if constexpr (at.found()) {
            static_assert(!detail::is_array_binding<Sampler>(at.binding),
                          "nile: this subspace is an array: use get<\"name\">(index)");
            return front().template evaluate<at.binding>(at.first, pixel().values_, at_);
        } else {
            return detail::unknown_subspace{};
        }
    }

    /// Element `index` of an array subspace (`bounce[index]`, typed samplers); std::out_of_range
    /// past its end (on the device: a precondition, docs/GPU.md).
    template <fixed_string Name>
    NILE_HOST_DEVICE auto get(std::size_t index) const {
        constexpr subspace_location at = located<Name>();
        if constexpr (at.found()) {
            static_assert(detail::is_array_binding<Sampler>(at.binding),
                          "nile: this subspace is not an array: use get<\"name\">() without an index");
            NILE_CHECK_RANGE(index < at.count, "nile: get<\"name\">(index) past the array's end",
                             detail::throw_index_past_array(Name.view(), index, at.count));
            return front().template evaluate<at.binding>(index, pixel().values_, at_);
        } else {
            return detail::unknown_subspace{};
        }
    }

    /// A scalar subspace named at run time; std::invalid_argument for an unknown name or an array.
    any_value get(std::string_view name) const {
        const subspace_location at = front().locate(name, false);
        return front().evaluate(at.binding, at.first, pixel().values_, at_);
    }

    /// Element `index` of an array subspace named at run time; std::out_of_range past its end.
    any_value get(std::string_view name, std::size_t index) const {
        const subspace_location at = front().locate(name, true);
        if (index >= at.count) detail::throw_index_past_array(name, index, at.count);
        return front().evaluate(at.binding, index, pixel().values_, at_);
    }

    /// The subspace a list_subspaces entry names; std::invalid_argument for another spec's entry.
    any_value get(const subspace_entry& entry) const {
        check_entry(front().plan(), entry);
        return front().evaluate(entry.binding, entry.index, pixel().values_, at_);
    }

    /// The gets by a name chosen at run time, as the value type T the caller expects (value1,
    /// value2 or value3): std::invalid_argument "subspace 'lens' holds a value2 (a 2D point);
    /// get_as asked for a value1 (a 1D value)" where the subspace holds another.
    template <class T>
    T get_as(std::string_view name) const {
        return value_as<T>(get(name), name);
    }
    template <class T>
    T get_as(std::string_view name, std::size_t index) const {
        return value_as<T>(get(name, index), name, index);
    }
    template <class T>
    T get_as(const subspace_entry& entry) const {
        return value_as<T>(get(entry), entry.label);
    }

    /// `Dims` (1 or 2) dimensions past the spec for any 64-bit key (padded.hpp): per pixel and
    /// key a (0,m,1)/(0,m,2)-net in s for each pass; a pure function of (pixel, s, seed, key).
    template <int Dims>
    NILE_HOST_DEVICE auto padded(std::uint64_t key) const noexcept {
        const sampler_core& core = front().core_;
        return padded_value<Dims>(core.padding_word(pixel().key_.morton, key), core.indexer().log2_spp(), at_.s);
    }

private:
    /// Where the typed sampler's subspace Name lives, found while compiling; not found (after
    /// the static assertion that says why) for a dynamic sampler or a name the spec lacks.
    template <fixed_string Name>
    static consteval subspace_location located() {
        if constexpr (!Sampler::typed) {
            static_assert(detail::names_known_only_at_run_time<Sampler>::reported);
            return {};
        } else if constexpr (!Sampler::valid_spec) {
            return {}; // the spec's error is reported (checked_spec), not a second one about its names
        } else {
            constexpr subspace_location at = find_subspace(Sampler::plan, Name.view());
            if constexpr (!at.found())
                detail::no_subspace_named<detail::name_of<Name>, detail::subspaces_of<Sampler::plan>>();
            return at;
        }
    }

    friend pixel_handle<Sampler>;
    friend sample_batch<Sampler>;
    static constexpr bool refers = std::is_pointer_v<Pixel>;
    static_assert(std::is_same_v<Pixel, const pixel_handle<Sampler>*> || std::is_same_v<Pixel, pixel_handle<Sampler>>);

    // The position is built in place: a copy of it, just written, would be read back whole before
    // its narrow stores had landed (a store-forwarding stall on every sample).
    NILE_HOST_DEVICE sample_handle(Pixel pixel, sample_position at) : pixel_{pixel}, at_{at} {}

    NILE_HOST_DEVICE const pixel_handle<Sampler>& pixel() const noexcept {
        if constexpr (refers)
            return *pixel_;
        else
            return pixel_;
    }
    NILE_HOST_DEVICE const sampler_front<Sampler>& front() const noexcept { return *pixel().sampler_; }

    Pixel pixel_;
    sample_position at_;
};

/// Consecutive samples of one pixel, their positions found once, whose subspaces and film fill
/// callers' ranges: the batch path (DESIGN §7), bit for bit what each sample's get and film()
/// give. Each fill runs the element's arithmetic in a loop the compiler vectorises across the
/// samples, on the widest vector instructions the CPU has (sampler_core::fill,
/// core/wide_loop.hpp). Refers to its pixel handle, which must outlive it.
template <class Sampler>
class sample_batch {
public:
    /// The most samples a batch holds (2 KiB of positions): as many as sampler_core's fills take.
    static constexpr std::size_t capacity = sampler_core::batch_capacity;

    std::size_t size() const noexcept { return size_; }

    /// The batch's samples of the scalar subspace Name (typed samplers) into out, a contiguous
    /// range of size() values of its type; std::invalid_argument for another size.
    template <fixed_string Name, class Out>
    void fill(Out&& out) const {
        constexpr subspace_location at = named_sample::template located<Name>();
        if constexpr (at.found()) {
            static_assert(!detail::is_array_binding<Sampler>(at.binding),
                          "nile: this subspace is an array: use fill<\"name\">(index, out)");
            fill_binding<at.binding>(at.first, std::forward<Out>(out));
        }
    }

    /// The batch's samples of element `index` of the array subspace Name into out;
    /// std::out_of_range past the array's end.
    template <fixed_string Name, class Out>
    void fill(std::size_t index, Out&& out) const {
        constexpr subspace_location at = named_sample::template located<Name>();
        if constexpr (at.found()) {
            static_assert(detail::is_array_binding<Sampler>(at.binding),
                          "nile: this subspace is not an array: use fill<\"name\">(out) without an index");
            if (index >= at.count) detail::throw_index_past_array(Name.view(), index, at.count);
            fill_binding<at.binding>(index, std::forward<Out>(out));
        }
    }

    /// The batch's film positions into out (size() of them).
    void fill_film(std::span<value2> out) const {
        check_size(out.size());
        front().core_.fill_film(positions(), pixel_->film_key_, out.data());
    }

private:
    friend pixel_handle<Sampler>;
    using named_sample = sample_handle<Sampler, const pixel_handle<Sampler>*>;

    sample_batch(const pixel_handle<Sampler>& pixel, std::uint64_t first, std::size_t count)
        : pixel_{&pixel}, size_{count} {
        if (count > capacity)
            throw std::length_error("nile: a batch holds at most " + std::to_string(capacity) + " samples, not " +
                                    std::to_string(count));
        if (count != 0 && count - 1 > ~std::uint64_t{0} - first)
            throw std::out_of_range("nile: a batch of " + std::to_string(count) + " samples from sample " +
                                    std::to_string(first) + " runs past sample 2^64 - 1");
        for (std::size_t i = 0; i < count; ++i) at_[i] = pixel.position(first + i);
    }

    template <int Binding, class Out>
    void fill_binding(std::size_t element, Out&& out) const {
        using value = decltype(front().template evaluate<Binding>(element, pixel_->values_, at_[0]));
        static_assert(detail::fill_output<value, Out>::checked);
        const std::span<value> to{out};
        check_size(to.size());
        front().template fill<Binding>(element, pixel_->values_, positions(), to.data());
    }

    void check_size(std::size_t n) const {
        if (n != size_)
            throw std::invalid_argument("nile: fill's out holds " + std::to_string(n) + " values for a batch of " +
                                        std::to_string(size_) + " samples");
    }

    std::span<const sample_position> positions() const noexcept { return {at_.data(), size_}; }
    const sampler_front<Sampler>& front() const noexcept { return *pixel_->sampler_; }

    const pixel_handle<Sampler>* pixel_;
    std::size_t size_;
    std::array<sample_position, capacity> at_; // the first size_ are the batch's
};

/// get<"name">(sample) as a free function, for use in templates.
template <fixed_string Name, class Sample>
auto get(const Sample& sample) {
    return sample.template get<Name>();
}

template <fixed_string Name, class Sample>
auto get(const Sample& sample, std::size_t index) {
    return sample.template get<Name>(index);
}

} // namespace nile
