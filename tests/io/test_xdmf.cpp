// XDMF sidecar: well-formed XML, one time step per snapshot, and every HDF5 path it
// references exists in the .h5 file with the dimensions it states.
#include <gtest/gtest.h>

#include <regex>

#include "io/h5_util.h"
#include "io/hdf5_snapshots.h"
#include "io_test_util.h"

namespace bedlab {
namespace {

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Minimal well-formedness check: tags nest and close in order (no attributes with '>').
bool tags_balanced(const std::string& xml, std::string* why) {
  std::vector<std::string> stack;
  std::regex tag(R"(<(/?)([A-Za-z_][\w.-]*)[^<>]*?(/?)>)");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    if (m[3] == "/") continue;  // <Empty/>
    if (m[1] == "/") {
      if (stack.empty() || stack.back() != m[2]) {
        *why = "unexpected </" + m[2].str() + ">";
        return false;
      }
      stack.pop_back();
    } else {
      stack.push_back(m[2]);
    }
  }
  if (!stack.empty()) *why = "unclosed <" + stack.back() + ">";
  return stack.empty();
}

TEST(Xdmf, SidecarListsEverySnapshotAndPointsIntoTheFile) {
  test::TempDir dir;
  const std::string path = dir.file("run.h5");
  SnapshotWriter w(path, Json::object(), Json::object());
  EXPECT_EQ(w.xdmf_path(), dir.file("run.xmf"));
  for (int s = 0; s < 4; ++s) {
    Frame f = test::sample_frame(20 + s, 0.05 * s, s);
    if (s % 2 == 1) f.field = test::sample_field(3, 4, 2);  // gas in snapshots 1 and 3
    w.write(f);
    // Regenerated after every write: always as many time steps as snapshots.
    const std::string xml = test::slurp(w.xdmf_path());
    EXPECT_EQ(count_of(xml, "<Topology TopologyType=\"Polyvertex\""), static_cast<std::size_t>(s + 1));
  }
  const std::string xml = test::slurp(w.xdmf_path());
  std::string why;
  EXPECT_TRUE(tags_balanced(xml, &why)) << why;
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count_of(xml, "CollectionType=\"Temporal\""), 2u);  // particles + gas
  EXPECT_EQ(count_of(xml, "<Time Value="), 4u + 2u);
  EXPECT_EQ(count_of(xml, "TopologyType=\"3DCoRectMesh\""), 2u);
  EXPECT_NE(xml.find("<Time Value=\"0.1\"/>"), std::string::npos);
  // Node dimensions of the mesh are cells + 1, in z y x order.
  EXPECT_NE(xml.find("Dimensions=\"3 5 4\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfElements=\"23\""), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file(".run.xmf.tmp")));

  // Every "run.h5:/path" item names an existing dataset whose shape matches Dimensions.
  std::regex item(R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*Format="HDF">run\.h5:([^<]+)</DataItem>)re");
  std::size_t items = 0;
  h5::H5Session session;
  h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_TRUE(file.valid());
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), item); it != std::sregex_iterator(); ++it, ++items) {
    const std::string dataset = (*it)[2];
    std::vector<hsize_t> dims = h5::dataset_dims(file, dataset);
    std::string shape;
    for (std::size_t k = 0; k < dims.size(); ++k) shape += (k ? " " : "") + std::to_string(dims[k]);
    EXPECT_EQ(shape, (*it)[1].str()) << dataset;
  }
  EXPECT_EQ(items, 4u * 5u + 2u * 2u);  // 5 particle arrays per snapshot, 2 gas fields twice
}

TEST(Xdmf, DocumentEscapesNames) {
  XdmfSnapshot s;
  s.group = "/snapshots/000000";
  s.particles = 1;
  s.has_field = true;
  s.field.nx = s.field.ny = s.field.nz = 1;
  s.field.names = {"a<b&c"};
  const std::string xml = xdmf_document("x&y.h5", {s});
  EXPECT_NE(xml.find("Name=\"a&lt;b&amp;c\""), std::string::npos);
  EXPECT_NE(xml.find("x&amp;y.h5:/snapshots/000000/position"), std::string::npos);
  EXPECT_EQ(xml.find("a<b"), std::string::npos);
}

}  // namespace
}  // namespace bedlab
