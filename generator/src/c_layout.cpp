#include "c_layout.h"

#include <algorithm>
#include <stdexcept>

namespace magmpc::gen {

namespace {
std::size_t round_up(std::size_t n, std::size_t a) { return (n + a - 1) / a * a; }
}  // namespace

CLayout::CLayout(std::size_t real_size) : real_(real_size), frames_(1) {}

void CLayout::field(std::size_t size, long count) {
    if (count <= 0) throw std::logic_error("a C array needs at least one element");
    member(size * static_cast<std::size_t>(count), size);
}

void CLayout::member(std::size_t size, std::size_t align) {
    Frame& f = frames_.back();
    if (f.is_union) f.offset = std::max(f.offset, size);
    else f.offset = round_up(f.offset, align) + size;
    f.align = std::max(f.align, align);
}

void CLayout::open(bool is_union) { frames_.push_back(Frame{is_union, 0, 1}); }

void CLayout::close() {
    if (frames_.size() < 2) throw std::logic_error("CLayout::close without open");
    const Frame f = frames_.back();
    frames_.pop_back();
    member(round_up(f.offset, f.align), f.align);
}

std::size_t CLayout::size() const { return round_up(frames_.front().offset, frames_.front().align); }

std::size_t CLayout::align() const { return frames_.front().align; }

}  // namespace magmpc::gen
