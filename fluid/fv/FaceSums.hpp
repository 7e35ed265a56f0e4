#pragma once
/// \file FaceSums.hpp
/// Sums of face contributions over each cell's faces, threaded over the cells.

#include "fluid/fv/Mesh.hpp"
#include "fluid/fv/Parallel.hpp"

#include <type_traits>

namespace fsi::fluid::fv {

/// For every cell c, store(c, s) with s the sum over the faces f of c of value(f) where c owns f
/// and of -value(f) where it is f's neighbour (a boundary face counts for its owner only).
/// Threaded over the cells; each sum is made from zero in the cell's ascending face order, the
/// order of a serial loop over the faces, so it is that loop's sum bit for bit whatever the
/// number of threads. `value` is called twice per internal face: give it values computed
/// beforehand. T is double or Vec3.
template <class T, class Value, class Store>
void sumOverCellFaces(const Mesh& mesh, const Value& value, const Store& store) {
  const IndexLists& cf = mesh.cellFaces();
  const auto& own = mesh.owner();
  const int n = mesh.nCells();
#pragma omp parallel for schedule(static) if (n > parallelLoopSize)
  for (int c = 0; c < n; ++c) {
    T sum;
    if constexpr (std::is_same_v<T, double>) sum = 0.0;
    else sum = T::Zero();
    for (const int f : cf[c]) {
      if (own[f] == c) sum += value(f);
      else sum -= value(f);
    }
    store(c, sum);
  }
}

} // namespace fsi::fluid::fv
