#include "io/xdmf_writer.h"

#include <charconv>
#include <filesystem>
#include <sstream>

#include "io/atomic_file.h"

namespace bedlab {

namespace {

std::string num(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string leaf(const std::string& group) { return group.substr(group.rfind('/') + 1); }

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

void data_item(std::ostringstream& x, const std::string& dims, const char* type, int precision,
               const std::string& h5, const std::string& dataset) {
  x << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
    << "\" Format=\"HDF\">" << xml_escape(h5) << ":" << xml_escape(dataset) << "</DataItem>\n";
}

void particle_grid(std::ostringstream& x, const std::string& h5, const XdmfSnapshot& s) {
  const std::string n = std::to_string(s.particles), n3 = n + " 3";
  x << "      <Grid Name=\"particles_" << xml_escape(leaf(s.group)) << "\" GridType=\"Uniform\">\n"
    << "        <Time Value=\"" << num(s.time_s) << "\"/>\n"
    << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
    << "        <Geometry GeometryType=\"XYZ\">\n";
  data_item(x, n3, "Float", s.real_bytes, h5, s.group + "/position");
  x << "        </Geometry>\n";
  struct A { const char* name; const char* kind; const std::string* dims; const char* type; int prec; };
  const A attrs[] = {{"velocity", "Vector", &n3, "Float", s.real_bytes},
                     {"angular_velocity", "Vector", &n3, "Float", s.real_bytes},
                     {"diameter", "Scalar", &n, "Float", s.real_bytes},
                     {"id", "Scalar", &n, "Int", s.int_bytes}};
  for (const A& a : attrs) {
    if (!s.has_spin && std::string(a.name) == "angular_velocity") continue;
    x << "        <Attribute Name=\"" << a.name << "\" AttributeType=\"" << a.kind << "\" Center=\"Node\">\n";
    data_item(x, *a.dims, a.type, a.prec, h5, s.group + "/" + a.name);
    x << "        </Attribute>\n";
  }
  x << "      </Grid>\n";
}

// 3DCoRectMesh: Dimensions are node counts in z y x order; the values are cell-centred.
void gas_grid(std::ostringstream& x, const std::string& h5, const XdmfSnapshot& s) {
  const XdmfGasField& f = s.field;
  const std::string cells = std::to_string(f.nz) + " " + std::to_string(f.ny) + " " + std::to_string(f.nx);
  x << "      <Grid Name=\"gas_" << xml_escape(leaf(s.group)) << "\" GridType=\"Uniform\">\n"
    << "        <Time Value=\"" << num(s.time_s) << "\"/>\n"
    << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << f.nz + 1 << " " << f.ny + 1 << " "
    << f.nx + 1 << "\"/>\n"
    << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
    << "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
    << num(f.origin.z) << " " << num(f.origin.y) << " " << num(f.origin.x) << "</DataItem>\n"
    << "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">"
    << num(f.spacing.z) << " " << num(f.spacing.y) << " " << num(f.spacing.x) << "</DataItem>\n"
    << "        </Geometry>\n";
  for (const std::string& name : f.names) {
    x << "        <Attribute Name=\"" << xml_escape(name) << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
    data_item(x, cells, "Float", 4, h5, s.group + "/gas/" + name);
    x << "        </Attribute>\n";
  }
  x << "      </Grid>\n";
}

}  // namespace

std::string xdmf_document(const std::string& h5_file_name, const std::vector<XdmfSnapshot>& snapshots) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfSnapshot& s : snapshots) particle_grid(x, h5_file_name, s);
  x << "    </Grid>\n";
  bool any_field = false;
  for (const XdmfSnapshot& s : snapshots) any_field = any_field || s.has_field;
  if (any_field) {
    x << "    <Grid Name=\"gas\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const XdmfSnapshot& s : snapshots)
      if (s.has_field) gas_grid(x, h5_file_name, s);
    x << "    </Grid>\n";
  }
  x << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

void write_xdmf(const std::string& xmf_path, const std::string& h5_file_name,
                const std::vector<XdmfSnapshot>& snapshots) {
  io::write_text_atomic(xmf_path, xdmf_document(h5_file_name, snapshots));
}

std::string xdmf_path_for(const std::string& h5_path) {
  return std::filesystem::path(h5_path).replace_extension(".xmf").string();
}

}  // namespace bedlab
