#include "solver/io/hdf5_file.hpp"

#include <stdexcept>

namespace adl::io {

namespace {
H5::H5Object* open_object(H5::H5File& f, const std::string& path, H5::Group& g, H5::DataSet& d) {
  if (path == "/" || path.empty()) {
    g = f.openGroup("/");
    return &g;
  }
  if (f.childObjType(path) == H5O_TYPE_DATASET) {
    d = f.openDataSet(path);
    return &d;
  }
  g = f.openGroup(path);
  return &g;
}
}  // namespace

H5Writer::H5Writer(const std::string& path) : path_(path) {
  H5::Exception::dontPrint();
  try {
    file_ = H5::H5File(path, H5F_ACC_TRUNC);
  } catch (const H5::Exception&) {
    throw std::runtime_error("cannot create HDF5 file '" + path + "'");
  }
}

void H5Writer::group(const std::string& path) {
  std::string partial;
  size_t pos = 0;
  while (pos != std::string::npos) {
    pos = path.find('/', pos + 1);
    partial = path.substr(0, pos);
    if (partial.empty() || partial == "/") continue;
    if (H5Lexists(file_.getId(), partial.c_str(), H5P_DEFAULT) <= 0) file_.createGroup(partial);
  }
}

void H5Writer::dataset(const std::string& path, const std::vector<double>& data,
                       const std::string& unit, const std::string& description) {
  const size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  hsize_t dims[1] = {data.size()};
  H5::DataSpace space(1, dims);
  H5::DataSet ds = file_.createDataSet(path, H5::PredType::NATIVE_DOUBLE, space);
  if (!data.empty()) ds.write(data.data(), H5::PredType::NATIVE_DOUBLE);
  attribute(path, "unit", unit);
  attribute(path, "description", description);
}

void H5Writer::dataset_int(const std::string& path, const std::vector<int>& data,
                           const std::string& description) {
  const size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  hsize_t dims[1] = {data.size()};
  H5::DataSpace space(1, dims);
  H5::DataSet ds = file_.createDataSet(path, H5::PredType::NATIVE_INT, space);
  if (!data.empty()) ds.write(data.data(), H5::PredType::NATIVE_INT);
  attribute(path, "unit", std::string("1"));
  attribute(path, "description", description);
}

void H5Writer::attribute(const std::string& object, const std::string& name, double value) {
  H5::Group g;
  H5::DataSet d;
  H5::H5Object* obj = open_object(file_, object, g, d);
  H5::Attribute a = obj->createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace());
  a.write(H5::PredType::NATIVE_DOUBLE, &value);
}

void H5Writer::attribute(const std::string& object, const std::string& name,
                         const std::string& value) {
  H5::Group g;
  H5::DataSet d;
  H5::H5Object* obj = open_object(file_, object, g, d);
  H5::StrType type(H5::PredType::C_S1, value.empty() ? 1 : value.size());
  H5::Attribute a = obj->createAttribute(name, type, H5::DataSpace());
  a.write(type, value.empty() ? std::string(" ") : value);
}

void H5Writer::provenance(const Params& params, const std::string& command_line,
                          const std::string& scene) {
  group("/provenance");
  attribute("/provenance", "program", std::string("adlayer"));
  attribute("/provenance", "version", std::string(ADL_VERSION));
  attribute("/provenance", "command_line", command_line);
  if (!scene.empty()) attribute("/provenance", "scene", scene);
  group("/parameters");
  const auto& table = param_table();
  for (size_t i = 0; i < table.size(); ++i) {
    const auto& spec = table[i];
    if (spec.kind == ParamKind::Choice)
      attribute("/parameters", spec.name, format_param_value(spec, params.value_at(i)));
    else
      attribute("/parameters", spec.name, params.value_at(i));
    attribute("/parameters", spec.name + ".unit", spec.unit);
  }
}

H5Reader::H5Reader(const std::string& path) : path_(path) {
  H5::Exception::dontPrint();
  try {
    if (H5::H5File::isHdf5(path) <= 0) fail("not an HDF5 file");
    file_ = H5::H5File(path, H5F_ACC_RDONLY);
  } catch (const H5::Exception&) {
    fail("cannot open");
  }
}

void H5Reader::fail(const std::string& what) const {
  throw std::runtime_error("HDF5 file '" + path_ + "': " + what);
}

bool H5Reader::exists(const std::string& p) const {
  if (p == "/") return true;
  std::string partial;
  size_t pos = 0;
  while (pos != std::string::npos) {  // each level must exist before asking for the next
    pos = p.find('/', pos + 1);
    partial = p.substr(0, pos);
    if (H5Lexists(file_.getId(), partial.c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return true;
}

std::vector<double> H5Reader::dataset(const std::string& p) const {
  if (!exists(p)) fail("missing dataset '" + p + "'");
  try {
    H5::DataSet ds = file_.openDataSet(p);
    H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 1) fail("dataset '" + p + "' is not one-dimensional");
    hsize_t n = 0;
    space.getSimpleExtentDims(&n);
    std::vector<double> v(n);
    if (n) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    return v;
  } catch (const H5::Exception&) {
    fail("cannot read dataset '" + p + "'");
  }
}

bool H5Reader::has_attribute(const std::string& object, const std::string& name) const {
  if (!exists(object)) return false;
  return H5Aexists_by_name(file_.getId(), object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

double H5Reader::attribute_double(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) fail("missing attribute '" + name + "' of '" + object + "'");
  try {
    H5::Group g;
    H5::DataSet d;
    H5::Attribute a = open_object(file_, object, g, d)->openAttribute(name);
    if (a.getTypeClass() != H5T_FLOAT && a.getTypeClass() != H5T_INTEGER)
      fail("attribute '" + name + "' of '" + object + "' is not a number");
    double v = 0;
    a.read(H5::PredType::NATIVE_DOUBLE, &v);
    return v;
  } catch (const H5::Exception&) {
    fail("cannot read attribute '" + name + "' of '" + object + "'");
  }
}

std::string H5Reader::attribute_string(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) fail("missing attribute '" + name + "' of '" + object + "'");
  try {
    H5::Group g;
    H5::DataSet d;
    H5::Attribute a = open_object(file_, object, g, d)->openAttribute(name);
    if (a.getTypeClass() != H5T_STRING) fail("attribute '" + name + "' of '" + object + "' is not text");
    std::string v;
    a.read(a.getStrType(), v);
    return v;
  } catch (const H5::Exception&) {
    fail("cannot read attribute '" + name + "' of '" + object + "'");
  }
}

std::vector<std::string> H5Reader::attribute_names(const std::string& object) const {
  if (!exists(object)) fail("missing object '" + object + "'");
  H5::Group g;
  H5::DataSet d;
  H5::H5Object* obj = open_object(file_, object, g, d);
  std::vector<std::string> names;
  for (int i = 0, n = obj->getNumAttrs(); i < n; ++i) names.push_back(obj->openAttribute(unsigned(i)).getName());
  return names;
}

std::vector<std::string> H5Reader::children(const std::string& group) const {
  if (!exists(group)) fail("missing group '" + group + "'");
  H5::Group g = file_.openGroup(group);
  std::vector<std::string> names;
  for (hsize_t i = 0, n = g.getNumObjs(); i < n; ++i) names.push_back(g.getObjnameByIdx(i));
  return names;
}

}  // namespace adl::io
