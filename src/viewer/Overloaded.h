// SPDX-License-Identifier: MIT
#pragma once
// std::visit over a set of lambdas, one per alternative of a ViewerCommand.

namespace shadelab::viewer {

template <typename... F> struct Overloaded : F... { using F::operator()...; };
template <typename... F> Overloaded(F...) -> Overloaded<F...>;

} // namespace shadelab::viewer
