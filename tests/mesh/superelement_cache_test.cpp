// The link bodies' superelement cache (mesh/superelement_cache.hpp) on real Gmsh meshes of a
// coarse tet10 tube: built once, read back bit for bit by another process's cache, rebuilt
// when the file is damaged or belongs to other inputs, shared by threads (one build), and
// running in memory only, with a message, when its folder cannot be written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "mesh/superelement_cache.hpp"
#include "tests/support/temp_folder.hpp"

namespace pkm::mesh {
namespace {

namespace fs = std::filesystem;

LinkBody coarse_body() {
  LinkBody b;
  b.element = fem::SolidType::Tet10;
  b.element_size_m = 6e-3;
  return b;
}

fs::path fresh_folder(const char* name) {
  return pkm::testing::fresh_temp_path(name);
}

TEST(SuperelementCache, BuildsOnceAndAnotherCacheReadsTheSameMatrix) {
  const fs::path dir = fresh_folder("pkmfem_se_cache_read");
  std::ostringstream log;
  SuperelementCache first(dir.string(), &log);
  const auto a = first.link(coarse_body());
  const auto again = first.link(coarse_body());
  EXPECT_EQ(a.get(), again.get());  // the same object from memory
  EXPECT_EQ(first.stats().built, 1);
  ASSERT_TRUE(fs::exists(first.file_for(coarse_body())));
  SuperelementCache second(dir.string(), &log);
  const auto b = second.link(coarse_body());
  EXPECT_EQ(second.stats().read, 1);
  EXPECT_EQ(second.stats().built, 0);
  EXPECT_EQ(a->stiffness, b->stiffness);
  EXPECT_EQ(a->recovery, b->recovery);
  EXPECT_NE(log.str().find("read"), std::string::npos) << log.str();
  fs::remove_all(dir);
}

TEST(SuperelementCache, DamagedOrForeignFilesAreRebuiltNeverUsed) {
  const fs::path dir = fresh_folder("pkmfem_se_cache_damage");
  std::ostringstream log;
  const LinkBody body = coarse_body();
  LinkBody stiffer = body;
  stiffer.material.youngs_modulus_pa *= 2;
  {
    SuperelementCache c(dir.string(), &log);
    (void)c.link(body);
    (void)c.link(stiffer);
    EXPECT_NE(c.file_for(body), c.file_for(stiffer));
    EXPECT_EQ(c.stats().built, 2);
  }
  SuperelementCache probe(dir.string());
  const std::string path = probe.file_for(body);
  // Damage: flip a byte in the middle.
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(path) / 2));
    f.put('\x5a');
  }
  SuperelementCache after_damage(dir.string(), &log);
  const auto rebuilt = after_damage.link(body);
  EXPECT_EQ(after_damage.stats().refused, 1);
  EXPECT_EQ(after_damage.stats().built, 1);
  EXPECT_NE(log.str().find("checksum"), std::string::npos) << log.str();
  // Foreign: the stiffer body's file under this body's name.
  fs::copy_file(probe.file_for(stiffer), path, fs::copy_options::overwrite_existing);
  SuperelementCache after_swap(dir.string(), &log);
  const auto own = after_swap.link(body);
  EXPECT_EQ(after_swap.stats().refused, 1);
  EXPECT_EQ(own->stiffness, rebuilt->stiffness);
  EXPECT_NE(log.str().find("other inputs"), std::string::npos) << log.str();
  fs::remove_all(dir);
}

TEST(SuperelementCache, ThreadsShareOneBuild) {
  SuperelementCache cache;  // memory only
  std::vector<std::shared_ptr<const fem::Superelement>> got(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i) threads.emplace_back([&, i] { got[i] = cache.link(coarse_body()); });
  for (auto& t : threads) t.join();
  EXPECT_EQ(cache.stats().built, 1);
  for (const auto& g : got) EXPECT_EQ(g.get(), got[0].get());
}

TEST(SuperelementCache, AFolderThatCannotBeWrittenRunsInMemoryAndSaysSo) {
  const fs::path blocker = fresh_folder("pkmfem_se_cache_blocker");
  std::ofstream(blocker) << "a file where the folder should be";
  std::ostringstream log;
  SuperelementCache cache((blocker / "superelements").string(), &log);
  const auto s = cache.link(coarse_body());
  EXPECT_EQ(s->stiffness.rows(), 12);
  EXPECT_EQ(cache.folder(), "");
  EXPECT_NE(log.str().find("running without the on-disk cache"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find(blocker.string()), std::string::npos) << log.str();
  fs::remove(blocker);
}

}  // namespace
}  // namespace pkm::mesh
