#include "solver/io/xdmf.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "solver/io/atomic_file.hpp"
#include "solver/io/hdf5_file.hpp"

namespace adl::io {

namespace {
std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

class Sidecar {
 public:
  Sidecar(const H5Reader& h5, std::string h5_name) : h5_(h5), h5_name_(std::move(h5_name)) {}

  // An HDF5 DataItem for a 1D dataset of n values.
  void hdf_item(const std::string& dataset, const std::string& indent) {
    const H5Reader::DatasetInfo info = h5_.dataset_info(dataset);
    x_ << indent << "<DataItem Format=\"HDF\" Dimensions=\"" << info.size << "\" NumberType=\""
       << (info.integer ? "Int" : "Float") << "\" Precision=\"" << info.bytes << "\">"
       << xml_escape(h5_name_ + ":" + dataset) << "</DataItem>\n";
  }

  // Node attributes: every numeric dataset of `group` with n values, but the coordinate.
  void attributes(const std::string& group, size_t n, const std::string& indent) {
    std::vector<std::string> names = h5_.children(group);
    std::sort(names.begin(), names.end());
    for (const auto& name : names) {
      const std::string d = group + "/" + name;
      if (name == "z_tilde" || !h5_.is_dataset(d) || h5_.dataset_info(d).size != n) continue;
      x_ << indent << "<Attribute Name=\"" << xml_escape(name)
         << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      hdf_item(d, indent + "  ");
      x_ << indent << "</Attribute>\n";
    }
  }

  // A profile: a 1 x 1 x n rectilinear mesh along x = z_tilde.
  void profile_grid(const std::string& group, double t) {
    const size_t n = h5_.dataset_info(group + "/z_tilde").size;
    const std::string in = "      ";
    x_ << "    <Grid Name=\"" << xml_escape(group.substr(group.rfind('/') + 1)) << "\" GridType=\"Uniform\">\n"
       << in << "<Time Value=\"" << number(t) << "\"/>\n"
       << in << "<Topology TopologyType=\"3DRectMesh\" Dimensions=\"1 1 " << n << "\"/>\n"
       << in << "<Geometry GeometryType=\"VXVYVZ\">\n";
    hdf_item(group + "/z_tilde", in + "  ");
    x_ << in << "  <DataItem Format=\"XML\" Dimensions=\"1\">0</DataItem>\n"
       << in << "  <DataItem Format=\"XML\" Dimensions=\"1\">0</DataItem>\n"
       << in << "</Geometry>\n";
    attributes(group, n, in);
    x_ << "    </Grid>\n";
  }

  // One species: n points at (z_tilde, 0, 0).
  void particle_grid(const std::string& group, const std::string& name) {
    const size_t n = h5_.dataset_info(group + "/z_tilde").size;
    const std::string in = "        ";
    std::string zeros;
    for (size_t k = 0; k < n; ++k) zeros += k ? " 0" : "0";
    x_ << "      <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
       << in << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
       << "\" NodesPerElement=\"1\"/>\n"
       << in << "<Geometry GeometryType=\"X_Y_Z\">\n";
    hdf_item(group + "/z_tilde", in + "  ");
    for (int k = 0; k < 2; ++k)
      x_ << in << "  <DataItem Format=\"XML\" Dimensions=\"" << n << "\">" << zeros << "</DataItem>\n";
    x_ << in << "</Geometry>\n";
    attributes(group, n, in);
    x_ << "      </Grid>\n";
  }

  void particles_step(const std::string& group, double t) {
    x_ << "    <Grid Name=\"" << xml_escape(group.substr(group.rfind('/') + 1))
       << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
       << "      <Time Value=\"" << number(t) << "\"/>\n";
    for (const char* species : {"neutrals", "ions"})
      if (h5_.exists(group + "/" + species)) particle_grid(group + "/" + species, species);
    x_ << "    </Grid>\n";
  }

  std::string build(const std::string& parent, bool particles, const std::string& title) {
    std::vector<std::string> names = h5_.children(parent);
    std::sort(names.begin(), names.end());  // t_0000, t_0001, ...: time order
    x_ << "<?xml version=\"1.0\" ?>\n"
       << "<Xdmf Version=\"2.0\">\n  <Domain>\n"
       << "    <Information Name=\"adlayer\" Value=\"" << xml_escape(title) << "\"/>\n"
       << "  <Grid Name=\"" << (particles ? "particles" : "profiles")
       << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& name : names) {
      const std::string g = parent + "/" + name;
      const double t = h5_.attribute_double(g, "t_tilde");
      if (particles) particles_step(g, t);
      else profile_grid(g, t);
    }
    x_ << "  </Grid>\n  </Domain>\n</Xdmf>\n";
    return x_.str();
  }

 private:
  const H5Reader& h5_;
  std::string h5_name_;
  std::ostringstream x_;
};
}  // namespace

std::string xdmf_path_for(const std::string& h5_path) {
  const size_t slash = h5_path.rfind('/');
  const size_t dot = h5_path.rfind('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (has_ext ? h5_path.substr(0, dot) : h5_path) + ".xmf";
}

std::string write_xdmf_sidecar(const std::string& h5_path) {
  const H5Reader h5(h5_path);
  const bool particles = h5.exists("/particles");
  if (!particles && !h5.exists("/profiles"))
    throw std::runtime_error("HDF5 file '" + h5_path + "': no /profiles or /particles for an XDMF sidecar");
  const size_t slash = h5_path.rfind('/');
  const std::string name = slash == std::string::npos ? h5_path : h5_path.substr(slash + 1);
  std::string title = name + ": adlayer";
  if (h5.has_attribute("/provenance", "solver")) title += " " + h5.attribute_string("/provenance", "solver");
  title += particles ? " particles" : " profiles";
  title += "; time in tilde units (eq. 15), units in the HDF5 attributes";
  Sidecar s(h5, name);
  const std::string xml = s.build(particles ? "/particles" : "/profiles", particles, title);
  const std::string out = xdmf_path_for(h5_path);
  write_file_atomically(out, xml);
  return out;
}

}  // namespace adl::io
