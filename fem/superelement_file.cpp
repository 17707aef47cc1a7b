#include "fem/superelement_file.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/hash.hpp"

namespace pkm::fem {
namespace {

static_assert(std::endian::native == std::endian::little, "the superelement file is little-endian");

constexpr std::string_view kMagic = "PKMSUPER";

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void put_text(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  void put_doubles(const double* p, std::size_t n) {
    put(static_cast<std::uint64_t>(n));
    out_.append(reinterpret_cast<const char*>(p), n * sizeof(double));
  }
  void put_ints(const std::vector<int>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (int x : v) put(static_cast<std::int32_t>(x));
  }
  void put_points(const std::vector<Vec3>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (const Vec3& p : v) out_.append(reinterpret_cast<const char*>(p.data()), 3 * sizeof(double));
  }
  void put_matrix(const Eigen::MatrixXd& m) {
    put(static_cast<std::uint64_t>(m.rows()));
    put(static_cast<std::uint64_t>(m.cols()));
    out_.append(reinterpret_cast<const char*>(m.data()), static_cast<std::size_t>(m.size()) * sizeof(double));
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& bytes, std::size_t end, const std::string& path) : b_(bytes), end_(end), path_(path) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw SuperelementFileError(fmt::format("corrupt superelement file {}: {}", path_, what));
  }
  void need(std::uint64_t n, const char* what) const {
    if (n > end_ - pos_) fail(fmt::format("truncated in {} ({} bytes needed, {} left)", what, n, end_ - pos_));
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::uint64_t count(const char* what, std::uint64_t element_size) {
    const auto n = get<std::uint64_t>(what);
    if (element_size > 0 && n > (end_ - pos_) / element_size) fail(fmt::format("{}: count {} too large", what, n));
    return n;
  }
  std::string text(const char* what) {
    const std::uint64_t n = count(what, 1);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<int> ints(const char* what) {
    const std::uint64_t n = count(what, 4);
    std::vector<int> v(n);
    for (auto& x : v) x = get<std::int32_t>(what);
    return v;
  }
  std::vector<Vec3> points(const char* what) {
    const std::uint64_t n = count(what, 24);
    std::vector<Vec3> v(n);
    for (auto& p : v) {
      std::memcpy(p.data(), b_.data() + pos_, 24);
      pos_ += 24;
    }
    return v;
  }
  Eigen::MatrixXd matrix(const char* what) {
    const auto rows = get<std::uint64_t>(what);
    const auto cols = get<std::uint64_t>(what);
    if (rows > (1u << 30) || cols > (1u << 30) || (cols > 0 && rows > (end_ - pos_) / 8 / cols)) {
      fail(fmt::format("{}: size {} x {} does not fit the file", what, rows, cols));
    }
    Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
    std::memcpy(m.data(), b_.data() + pos_, rows * cols * 8);
    pos_ += rows * cols * 8;
    return m;
  }
  [[nodiscard]] bool at_end() const { return pos_ == end_; }

 private:
  const std::string& b_;
  std::size_t end_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string encode_superelement(const Superelement& s, const std::string& identity) {
  Writer w;
  w.bytes() += kMagic;
  w.put(kSuperelementFormatVersion);
  w.put_text(identity);
  w.put_text(s.name);
  w.put(static_cast<std::uint8_t>(s.free ? 1 : 0));
  w.put_points(s.boundary_positions);
  w.put_ints(s.boundary_num_dofs);
  w.put_matrix(s.stiffness);
  w.put_points(s.model_positions);
  w.put_ints(s.model_num_dofs);
  w.put_ints(std::vector<int>(s.boundary_model_nodes.begin(), s.boundary_model_nodes.end()));
  w.put(static_cast<std::uint64_t>(s.model_solids.size()));
  for (const SolidElement& e : s.model_solids) {
    w.put(static_cast<std::uint8_t>(e.type));
    w.put(e.material);
    for (NodeId n : e.nodes) w.put(n);
  }
  w.put(static_cast<std::uint64_t>(s.model_materials.size()));
  for (const IsotropicMaterial& m : s.model_materials) {
    w.put(m.youngs_modulus_pa);
    w.put(m.poisson_ratio);
  }
  w.put_ints(s.anchor_dofs);
  w.put_ints(s.loaded_dofs);
  w.put_matrix(s.recovery);
  w.put(core::fnv1a64(w.bytes()));
  return std::move(w.bytes());
}

Superelement decode_superelement(const std::string& bytes, const std::string& identity, const std::string& path) {
  auto fail = [&](const std::string& what) {
    throw SuperelementFileError(fmt::format("corrupt superelement file {}: {}", path, what));
  };
  if (bytes.size() < kMagic.size() + 4 + 8 || bytes.compare(0, kMagic.size(), kMagic) != 0) {
    fail("not a pkmfem superelement file");
  }
  const std::size_t body = bytes.size() - 8;
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, 8);
  if (core::fnv1a64(std::string_view(bytes.data(), body)) != stored) fail("checksum mismatch (damaged or truncated)");
  Reader r(bytes, body, path);
  for (std::size_t i = 0; i < kMagic.size(); ++i) (void)r.get<char>("magic");
  const auto version = r.get<std::uint32_t>("version");
  if (version != kSuperelementFormatVersion) {
    throw SuperelementFileError(fmt::format("superelement file {} has format version {}, this pkmfem writes {}", path,
                                            version, kSuperelementFormatVersion));
  }
  if (r.text("identity") != identity) {
    throw SuperelementFileError(
        fmt::format("superelement file {} was built from other inputs than those asked for", path));
  }
  Superelement s;
  s.name = r.text("name");
  s.free = r.get<std::uint8_t>("free flag") != 0;
  s.boundary_positions = r.points("boundary positions");
  s.boundary_num_dofs = r.ints("boundary DOF counts");
  s.stiffness = r.matrix("stiffness");
  s.model_positions = r.points("model positions");
  s.model_num_dofs = r.ints("model DOF counts");
  for (int n : r.ints("boundary model nodes")) s.boundary_model_nodes.push_back(n);
  const std::uint64_t ns = r.count("solids", 1 + 4 + 20 * 4);
  s.model_solids.resize(ns);
  for (auto& e : s.model_solids) {
    const auto type = r.get<std::uint8_t>("solid type");
    if (type > static_cast<std::uint8_t>(SolidType::Hex20)) r.fail(fmt::format("solid type {}", type));
    e.type = static_cast<SolidType>(type);
    e.material = r.get<std::int32_t>("solid material");
    for (auto& n : e.nodes) n = r.get<std::int32_t>("solid node");
  }
  const std::uint64_t nmat = r.count("materials", 16);
  s.model_materials.resize(nmat);
  for (auto& m : s.model_materials) {
    m.youngs_modulus_pa = r.get<double>("material");
    m.poisson_ratio = r.get<double>("material");
  }
  s.anchor_dofs = r.ints("anchor DOFs");
  s.loaded_dofs = r.ints("loaded DOFs");
  s.recovery = r.matrix("recovery");
  if (!r.at_end()) fail("trailing bytes");
  int nb = 0, nm = 0;
  for (int d : s.boundary_num_dofs) nb += d;
  for (int d : s.model_num_dofs) nm += d;
  const bool consistent = s.boundary_positions.size() == s.boundary_num_dofs.size() &&
                          s.model_positions.size() == s.model_num_dofs.size() && s.stiffness.rows() == nb &&
                          s.stiffness.cols() == nb && s.recovery.rows() == nm &&
                          s.recovery.cols() == static_cast<Eigen::Index>(s.loaded_dofs.size()) &&
                          s.anchor_dofs.size() + s.loaded_dofs.size() == static_cast<std::size_t>(nb);
  if (!consistent) fail("sizes do not agree with each other");
  for (const auto* list : {&s.anchor_dofs, &s.loaded_dofs})
    for (int d : *list)
      if (d < 0 || d >= nb) fail(fmt::format("boundary DOF index {} outside [0, {})", d, nb));
  for (int d : s.boundary_num_dofs)
    if (d != 3 && d != 6) fail(fmt::format("a boundary node with {} DOFs", d));
  if (s.boundary_model_nodes.size() != s.boundary_positions.size()) fail("boundary model nodes do not match");
  const auto model_nodes = static_cast<NodeId>(s.model_positions.size());
  for (NodeId n : s.boundary_model_nodes)
    if (n < 0 || n >= model_nodes) fail(fmt::format("boundary model node {} outside the model", n));
  for (const SolidElement& e : s.model_solids) {
    if (e.material < 0 || static_cast<std::size_t>(e.material) >= s.model_materials.size())
      fail(fmt::format("solid material {} does not exist", e.material));
    for (int a = 0; a < num_nodes(e.type); ++a)
      if (e.nodes[static_cast<std::size_t>(a)] < 0 || e.nodes[static_cast<std::size_t>(a)] >= model_nodes)
        fail(fmt::format("solid node {} outside the model", e.nodes[static_cast<std::size_t>(a)]));
  }
  return s;
}

void write_superelement(const std::string& path, const Superelement& s, const std::string& identity) {
  const std::string bytes = encode_superelement(s, identity);
  core::write_file_atomically(
      path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

Superelement read_superelement(const std::string& path, const std::string& identity) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SuperelementFileError(fmt::format("cannot read superelement file {}", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  return decode_superelement(ss.str(), identity, path);
}

}  // namespace pkm::fem
