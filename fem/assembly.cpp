#include "fem/assembly.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/assert.hpp"
#include "fem/element_loop.hpp"
#include "fem/error.hpp"

namespace pkm::fem {
namespace {

// Reduced DOFs of an element: sorted unique reduced columns over the T rows of its DOFs.
template <class Dofs>
void element_reduced(const ConstraintTransformation& t, const Dofs& dofs, std::vector<int>& out) {
  out.clear();
  for (std::int64_t f : dofs)
    for (int c : t.columns(f)) out.push_back(c);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

template <class Dofs>
bool all_identity(const ConstraintTransformation& t, const Dofs& dofs) {
  for (std::int64_t f : dofs)
    if (!t.is_independent(f) && !t.columns(f).empty()) return false;
  return true;
}

}  // namespace

ReducedPattern::ReducedPattern(const Model& model, const DofMap& dofs, const ConstraintTransformation& t)
    : n_(t.num_reduced()) {
  if (n_ >= std::int64_t{1} << 31) throw InputError("assembly: more than 2^31 reduced DOFs");
  // Element -> reduced DOFs (CSR), then its transpose (DOF -> elements).
  std::vector<std::int64_t> eptr{0};
  std::vector<int> edofs;
  std::vector<int> scratch;
  for_each_element<false>(model, dofs, [&](const auto& d, const auto*) {
    element_reduced(t, d, scratch);
    edofs.insert(edofs.end(), scratch.begin(), scratch.end());
    eptr.push_back(static_cast<std::int64_t>(edofs.size()));
  });
  const std::size_t ne = eptr.size() - 1;
  const auto n = static_cast<std::size_t>(n_);
  std::vector<std::int64_t> dptr(n + 1, 0);
  for (int c : edofs) {
    PKM_ASSERT(c >= 0 && c < n_, "an element's reduced DOF lies in [0, n)");
    ++dptr[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t i = 0; i < n; ++i) dptr[i + 1] += dptr[i];
  std::vector<std::int32_t> delems(edofs.size());
  {
    std::vector<std::int64_t> fill(dptr.begin(), dptr.end() - 1);
    for (std::size_t e = 0; e < ne; ++e)
      for (std::int64_t p = eptr[e]; p < eptr[e + 1]; ++p)
        delems[static_cast<std::size_t>(fill[static_cast<std::size_t>(edofs[static_cast<std::size_t>(p)])]++)] =
            static_cast<std::int32_t>(e);
  }
  // Column j: rows i <= j of every element containing j (marker de-duplication).
  std::vector<int> marker(n, -1);
  col_ptr_.assign(n + 1, 0);
  rows_.reserve(edofs.size() * 8);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t start = rows_.size();
    for (std::int64_t p = dptr[j]; p < dptr[j + 1]; ++p) {
      const auto e = static_cast<std::size_t>(delems[static_cast<std::size_t>(p)]);
      for (std::int64_t q = eptr[e]; q < eptr[e + 1]; ++q) {
        const int i = edofs[static_cast<std::size_t>(q)];
        PKM_ASSERT(q == eptr[e] || edofs[static_cast<std::size_t>(q - 1)] < i, "element DOF lists are sorted");
        if (i > static_cast<int>(j)) break;  // element lists are sorted
        if (marker[static_cast<std::size_t>(i)] != static_cast<int>(j)) {
          marker[static_cast<std::size_t>(i)] = static_cast<int>(j);
          rows_.push_back(i);
        }
      }
    }
    // Keep the diagonal in the pattern even for a DOF no element touches.
    if (marker[j] != static_cast<int>(j)) rows_.push_back(static_cast<int>(j));
    std::sort(rows_.begin() + static_cast<std::ptrdiff_t>(start), rows_.end());
    if (rows_.size() >= (std::size_t{1} << 31)) throw InputError("assembly: more than 2^31 nonzeros");
    col_ptr_[j + 1] = static_cast<int>(rows_.size());
  }
  rows_.shrink_to_fit();
  elem_ptr_ = std::move(eptr);
  elem_dofs_ = std::move(edofs);
  std::int64_t entries = 0;
  for (std::size_t e = 0; e < ne; ++e) {
    const std::int64_t m = elem_ptr_[e + 1] - elem_ptr_[e];
    entries += m * (m + 1) / 2;
  }
  if (entries <= kMaxScatterEntries) {
    scatter_ptr_.assign(ne + 1, 0);
    scatter_.reserve(static_cast<std::size_t>(entries));
    for (std::size_t e = 0; e < ne; ++e) {
      const int* d = elem_dofs_.data() + elem_ptr_[e];
      const std::int64_t m = elem_ptr_[e + 1] - elem_ptr_[e];
      for (std::int64_t b = 0; b < m; ++b) {
        const int* first = rows_.data() + col_ptr_[static_cast<std::size_t>(d[b])];
        const int* last = rows_.data() + col_ptr_[static_cast<std::size_t>(d[b]) + 1];
        for (std::int64_t a = 0; a <= b; ++a) {
          scatter_.push_back(static_cast<int>(std::lower_bound(first, last, d[a]) - rows_.data()));
        }
      }
      scatter_ptr_[e + 1] = static_cast<std::int64_t>(scatter_.size());
    }
  }
}

SparseMatrix ReducedPattern::make_matrix() const {
  SparseMatrix k(n_, n_);
  k.resizeNonZeros(static_cast<Eigen::Index>(rows_.size()));
  std::copy(col_ptr_.begin(), col_ptr_.end(), k.outerIndexPtr());
  std::copy(rows_.begin(), rows_.end(), k.innerIndexPtr());
  std::fill(k.valuePtr(), k.valuePtr() + rows_.size(), 0.0);
  return k;
}

AssemblyReport assemble(const Model& model, const DofMap& dofs, const ConstraintTransformation& t,
                        const ReducedPattern& pattern, SparseMatrix& k) {
  if (k.rows() != pattern.n_ || k.nonZeros() != pattern.nonzeros()) {
    throw InputError("assemble: matrix does not have the pattern's shape");
  }
  double* val = k.valuePtr();
  std::fill(val, val + k.nonZeros(), 0.0);
  const int* cp = pattern.col_ptr_.data();
  const int* rw = pattern.rows_.data();
  auto add = [&](int i, int j, double v) {  // i <= j
    const int* b = rw + cp[j];
    const int* e = rw + cp[j + 1];
    const int* p = std::lower_bound(b, e, i);
    val[p - rw] += v;
  };
  AssemblyReport report;
  const bool tabled = !pattern.scatter_ptr_.empty();
  std::size_t e = 0;
  std::vector<int> r;
  for_each_element<true>(model, dofs, [&](const auto& d, const auto* kp) {
    const auto& ke = *kp;
    ++report.num_elements;
    const double scale = ke.cwiseAbs().maxCoeff();
    if (scale > 0.0) {
      report.max_element_asymmetry =
          std::max(report.max_element_asymmetry, (ke - ke.transpose()).cwiseAbs().maxCoeff() / scale);
    }
    const int n = static_cast<int>(d.size());
    const int* red = pattern.elem_dofs_.data() + pattern.elem_ptr_[e];
    const auto nr = static_cast<int>(pattern.elem_ptr_[e + 1] - pattern.elem_ptr_[e]);
    const int* pos = tabled ? pattern.scatter_.data() + pattern.scatter_ptr_[e] : nullptr;
    ++e;
    // Upper pair (a <= b) of the element's reduced list -> value position.
    auto put = [&](int a, int b, double v) {
      if (pos != nullptr) {
        val[pos[b * (b + 1) / 2 + a]] += v;
      } else {
        add(red[a], red[b], v);
      }
    };
    auto local = [&](int col) { return static_cast<int>(std::lower_bound(red, red + nr, col) - red); };
    if (all_identity(t, d)) {
      r.assign(static_cast<std::size_t>(n), -1);
      for (int a = 0; a < n; ++a) {
        const auto cols = t.columns(d[static_cast<std::size_t>(a)]);
        r[static_cast<std::size_t>(a)] = cols.empty() ? -1 : local(cols[0]);
      }
      for (int b = 0; b < n; ++b) {
        const int rb = r[static_cast<std::size_t>(b)];
        if (rb < 0) continue;
        for (int a = 0; a < n; ++a) {
          const int ra = r[static_cast<std::size_t>(a)];
          if (ra >= 0 && ra <= rb) put(ra, rb, ke(a, b));
        }
      }
      return;
    }
    Eigen::MatrixXd te = Eigen::MatrixXd::Zero(n, nr);
    for (int a = 0; a < n; ++a) {
      const auto cols = t.columns(d[static_cast<std::size_t>(a)]);
      const auto coefs = t.coefficients(d[static_cast<std::size_t>(a)]);
      for (std::size_t p = 0; p < cols.size(); ++p) te(a, local(cols[p])) += coefs[p];
    }
    const Eigen::MatrixXd kr = te.transpose() * ke * te;
    for (int b = 0; b < nr; ++b)
      for (int a = 0; a <= b; ++a) put(a, b, kr(a, b));
  });
  return report;
}

Eigen::MatrixXd internal_forces(const Model& model, const DofMap& dofs, const Eigen::MatrixXd& u) {
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(u.rows(), u.cols());
  for_each_element<true>(model, dofs, [&](const auto& d, const auto* kp) {
    const auto& ke = *kp;
    const int n = static_cast<int>(d.size());
    Eigen::Matrix<double, kStaticDofCount<std::decay_t<decltype(d)>>, 1> ue;
    ue.resize(n);
    for (Eigen::Index c = 0; c < u.cols(); ++c) {
      for (int a = 0; a < n; ++a) ue[a] = u(d[static_cast<std::size_t>(a)], c);
      const auto fe = (ke * ue).eval();
      for (int a = 0; a < n; ++a) f(d[static_cast<std::size_t>(a)], c) += fe[a];
    }
  });
  return f;
}

}  // namespace pkm::fem
