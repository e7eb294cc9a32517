// Sizes of the runtime's C structs for one generated instance, evaluated from the runtime's own field tables
// (magmpc/mpc_layout.h, unicycle.h, linear.h, coils_layout.h): the table that declares a struct in C is the
// one the generator measures, so the manifest's sizes cannot drift from the code (and every generated .c
// asserts them against sizeof).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "magmpc/coils_layout.h"
#include "magmpc/linear.h"
#include "magmpc/mpc_layout.h"
#include "magmpc/unicycle.h"

namespace magmpc::gen {

/// The element count of an extent written as in C: `Extent{} [N][NX]` is N·NX, `Extent{}` is 1.
struct Extent {
    long n = 1;
    Extent operator[](long d) const { return {n * d}; }
};

/// The `real` of a table: float or double, as the spec's precision.
struct RealType {};

/// C layout rules of the targets (gcc on x86-64 and arm-none-eabi): natural alignment of float, double, int and
/// unsigned char, structs and unions padded to their alignment.
class CLayout {
public:
    explicit CLayout(std::size_t real_size);

    template <class T>
    std::size_t size_of() const;

    /// A member of `count` elements of `size` bytes (aligned to `size`).
    void field(std::size_t size, long count);
    /// A nested struct or union; close() adds it to the enclosing one.
    void open(bool is_union);
    void close();
    /// A member that is a whole struct of the given size and alignment (e.g. another CLayout's).
    void member(std::size_t size, std::size_t align);

    /// Size and alignment of the outermost struct.
    std::size_t size() const;
    std::size_t align() const;

private:
    struct Frame {
        bool is_union = false;
        std::size_t offset = 0;  // struct: the next free byte; union: the largest member
        std::size_t align = 1;
    };
    std::size_t real_;
    std::vector<Frame> frames_;
};

template <>
inline std::size_t CLayout::size_of<RealType>() const { return real_; }
template <>
inline std::size_t CLayout::size_of<int>() const { return 4; }
template <>
inline std::size_t CLayout::size_of<unsigned char>() const { return 1; }

}  // namespace magmpc::gen

/// Table callbacks for a CLayout named `layout` in scope.
/// A runtime macro's value as the header writes it (MAGMPC_NO_BOUND → "1e30").
#define MAGMPC_GEN_STRING_(x) #x
#define MAGMPC_GEN_STRING(x) MAGMPC_GEN_STRING_(x)
#define MAGMPC_GEN_FIELD(type, name, extent) layout.field(layout.size_of<type>(), (::magmpc::gen::Extent{} extent).n);
#define MAGMPC_GEN_GROUP(kind, name, fields) \
    layout.open(std::string(#kind) == "union");  \
    fields layout.close();
