#include "solver/io/hdf5_file.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "solver/io/atomic_file.hpp"
#include "solver/io/csv.hpp"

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

std::string h5_detail(const H5::Exception& e) {
  const std::string f = e.getFuncName(), m = e.getDetailMsg();
  return f.empty() ? m : f + ": " + m;
}
}  // namespace

// ---------------------------------------------------------------------------- H5Writer

H5Writer::H5Writer(const std::string& path) : path_(path) {
  H5::Exception::dontPrint();
  try {
    H5::FileAccPropList fapl;
    fapl.setCore(size_t(1) << 20, false);  // in memory, grown by 1 MiB; commit() writes it
    file_ = H5::H5File(path, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, fapl);
    open_ = true;
  } catch (const H5::Exception& e) {
    fail("cannot create (" + h5_detail(e) + ")");
  }
}

H5Writer::~H5Writer() {
  if (!open_) return;
  try {
    file_.close();  // in memory: nothing reaches the disk
  } catch (const H5::Exception&) {
  }
}

void H5Writer::fail(const std::string& what) const {
  throw std::runtime_error("HDF5 file '" + path_ + "': " + what);
}

void H5Writer::commit() {
  if (!open_) fail("already written or discarded");
  std::vector<char> image;
  try {
    file_.flush(H5F_SCOPE_GLOBAL);
    const ssize_t n = H5Fget_file_image(file_.getId(), nullptr, 0);
    if (n <= 0) fail("cannot take the image of the file");
    image.resize(size_t(n));
    if (H5Fget_file_image(file_.getId(), image.data(), image.size()) != n)
      fail("cannot take the image of the file");
    open_ = false;
    file_.close();
  } catch (const H5::Exception& e) {
    fail("cannot finish (" + h5_detail(e) + ")");
  }
  write_file_atomically(path_, image.data(), image.size());
}

void H5Writer::group(const std::string& path) {
  try {
    std::string partial;
    size_t pos = 0;
    while (pos != std::string::npos) {
      pos = path.find('/', pos + 1);
      partial = path.substr(0, pos);
      if (partial.empty() || partial == "/") continue;
      if (H5Lexists(file_.getId(), partial.c_str(), H5P_DEFAULT) <= 0) file_.createGroup(partial);
    }
  } catch (const H5::Exception& e) {
    fail("cannot create group '" + path + "' (" + h5_detail(e) + ")");
  }
}

void H5Writer::dataset(const std::string& path, const std::vector<double>& data,
                       const std::string& unit, const std::string& description) {
  const size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  try {
    hsize_t dims[1] = {data.size()};
    H5::DataSpace space(1, dims);
    H5::DataSet ds = file_.createDataSet(path, H5::PredType::NATIVE_DOUBLE, space);
    if (!data.empty()) ds.write(data.data(), H5::PredType::NATIVE_DOUBLE);
  } catch (const H5::Exception& e) {
    fail("cannot write dataset '" + path + "' (" + h5_detail(e) + ")");
  }
  attribute(path, "unit", unit);
  attribute(path, "description", description);
}

void H5Writer::dataset_int(const std::string& path, const std::vector<int>& data,
                           const std::string& description) {
  const size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  try {
    hsize_t dims[1] = {data.size()};
    H5::DataSpace space(1, dims);
    H5::DataSet ds = file_.createDataSet(path, H5::PredType::NATIVE_INT, space);
    if (!data.empty()) ds.write(data.data(), H5::PredType::NATIVE_INT);
  } catch (const H5::Exception& e) {
    fail("cannot write dataset '" + path + "' (" + h5_detail(e) + ")");
  }
  attribute(path, "unit", std::string("1"));
  attribute(path, "description", description);
}

void H5Writer::dataset(const std::string& path, const std::vector<double>& data, const Quantity& q) {
  dataset(path, data, q.unit, q.description);
  attribute(path, "si_unit", q.si_unit);
  attribute(path, "to_si", q.to_si);
}

void H5Writer::dataset_int64(const std::string& path, const std::vector<long long>& data,
                             const Quantity& q) {
  const size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  try {
    hsize_t dims[1] = {data.size()};
    H5::DataSpace space(1, dims);
    H5::DataSet ds = file_.createDataSet(path, H5::PredType::NATIVE_LLONG, space);
    if (!data.empty()) ds.write(data.data(), H5::PredType::NATIVE_LLONG);
  } catch (const H5::Exception& e) {
    fail("cannot write dataset '" + path + "' (" + h5_detail(e) + ")");
  }
  attribute(path, "unit", q.unit);
  attribute(path, "description", q.description);
  attribute(path, "si_unit", q.si_unit);
  attribute(path, "to_si", q.to_si);
}

void H5Writer::dataset_flags(const std::string& path, const std::vector<int>& data,
                             const std::vector<std::string>& meanings, const std::string& description) {
  std::vector<long long> wide(data.begin(), data.end());
  dataset_int64(path, wide, number(description));
  std::vector<int> codes;
  std::string words;
  for (size_t k = 0; k < meanings.size(); ++k) {
    codes.push_back(int(k));
    words += (k ? " " : "") + meanings[k];
  }
  attribute_ints(path, "flag_values", codes);
  attribute(path, "flag_meanings", words);
}

std::string H5Writer::time_group(const std::string& parent, size_t index, size_t count,
                                 double t_tilde, double t_yr) {
  const std::string g = parent + "/t_" + time_index(index, count);
  group(g);
  attribute(g, "t_tilde", t_tilde);
  attribute(g, "t_yr", t_yr);
  attribute(g, "time_label", time_label(t_tilde));
  return g;
}

void H5Writer::dataset_strings(const std::string& path, const std::vector<std::string>& data,
                               const std::string& description) {
  const size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  try {
    // fixed length (the longest entry and its terminator): read back without HDF5's global heap,
    // which a corrupt file can make HDF5 read out of bounds (found by fuzz_snapshot)
    size_t width = 1;
    for (const auto& e : data) width = std::max(width, e.size() + 1);
    std::vector<char> buffer(width * data.size(), '\0');
    for (size_t k = 0; k < data.size(); ++k) std::copy(data[k].begin(), data[k].end(), &buffer[k * width]);
    hsize_t dims[1] = {data.size()};
    H5::DataSpace space(1, dims);
    H5::StrType type(H5::PredType::C_S1, width);
    type.setStrpad(H5T_STR_NULLTERM);
    type.setCset(H5T_CSET_UTF8);
    H5::DataSet ds = file_.createDataSet(path, type, space);
    if (!data.empty()) ds.write(buffer.data(), type);
  } catch (const H5::Exception& e) {
    fail("cannot write dataset '" + path + "' (" + h5_detail(e) + ")");
  }
  if (!description.empty()) attribute(path, "description", description);
}

void H5Writer::attribute(const std::string& object, const std::string& name, double value) {
  try {
    H5::Group g;
    H5::DataSet d;
    H5::H5Object* obj = open_object(file_, object, g, d);
    H5::Attribute a = obj->createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace());
    a.write(H5::PredType::NATIVE_DOUBLE, &value);
  } catch (const H5::Exception& e) {
    fail("cannot write attribute '" + name + "' of '" + object + "' (" + h5_detail(e) + ")");
  }
}

void H5Writer::attribute_int(const std::string& object, const std::string& name, long long value) {
  try {
    H5::Group g;
    H5::DataSet d;
    H5::H5Object* obj = open_object(file_, object, g, d);
    H5::Attribute a = obj->createAttribute(name, H5::PredType::NATIVE_LLONG, H5::DataSpace());
    a.write(H5::PredType::NATIVE_LLONG, &value);
  } catch (const H5::Exception& e) {
    fail("cannot write attribute '" + name + "' of '" + object + "' (" + h5_detail(e) + ")");
  }
}

void H5Writer::attribute_ints(const std::string& object, const std::string& name,
                              const std::vector<int>& values) {
  try {
    H5::Group g;
    H5::DataSet d;
    H5::H5Object* obj = open_object(file_, object, g, d);
    hsize_t dims[1] = {values.size()};
    H5::Attribute a = obj->createAttribute(name, H5::PredType::NATIVE_INT, H5::DataSpace(1, dims));
    if (!values.empty()) a.write(H5::PredType::NATIVE_INT, values.data());
  } catch (const H5::Exception& e) {
    fail("cannot write attribute '" + name + "' of '" + object + "' (" + h5_detail(e) + ")");
  }
}

void H5Writer::attribute(const std::string& object, const std::string& name,
                         const std::string& value) {
  try {
    H5::Group g;
    H5::DataSet d;
    H5::H5Object* obj = open_object(file_, object, g, d);
    H5::StrType type(H5::PredType::C_S1, value.empty() ? 1 : value.size());
    H5::Attribute a = obj->createAttribute(name, type, H5::DataSpace());
    a.write(type, value.empty() ? std::string(" ") : value);
  } catch (const H5::Exception& e) {
    fail("cannot write attribute '" + name + "' of '" + object + "' (" + h5_detail(e) + ")");
  }
}

void H5Writer::provenance(const Params& params, const std::string& command_line,
                          const std::string& scene) {
  group("/provenance");
  attribute("/provenance", "program", std::string("adlayer"));
  attribute("/provenance", "version", std::string(ADL_VERSION));
  attribute("/provenance", "command_line", command_line);
  attribute_int("/provenance", "layout_version", kLayoutVersion);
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

// ---------------------------------------------------------------------------- H5Reader

H5Reader::H5Reader(const std::string& path) : path_(path) {
  H5::Exception::dontPrint();
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) fail("cannot open (no such file or not readable)");
  if (!S_ISREG(st.st_mode)) fail("not a regular file");
  file_bytes_ = static_cast<unsigned long long>(st.st_size);
  try {
    if (H5::H5File::isHdf5(path) <= 0) fail("not an HDF5 file");
    file_ = H5::H5File(path, H5F_ACC_RDONLY);
  } catch (const H5::Exception&) {
    fail("cannot open (not an HDF5 file, or a corrupt one)");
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

bool H5Reader::is_dataset(const std::string& p) const {
  if (p == "/" || !exists(p)) return false;
  try {
    return file_.childObjType(p) == H5O_TYPE_DATASET;
  } catch (const H5::Exception&) {
    fail("cannot inspect '" + p + "'");
  }
}

hsize_t H5Reader::checked_extent(H5::DataSet& ds, const std::string& p) const {
  H5::DataSpace space = ds.getSpace();
  if (space.getSimpleExtentNdims() != 1) fail("dataset '" + p + "' is not one-dimensional");
  hsize_t n = 0;
  space.getSimpleExtentDims(&n);
  const size_t element = ds.getDataType().getSize();
  // Every element adlayer writes is stored (no compression, no fill-only datasets): an extent
  // that needs more bytes than the file has is forged or corrupt; refuse before allocating.
  if (element == 0 || n > file_bytes_ / element)
    fail("dataset '" + p + "' claims " + std::to_string(n) + " elements, more than the file's " +
         std::to_string(file_bytes_) + " bytes can hold (corrupt file?)");
  return n;
}

std::vector<double> H5Reader::dataset(const std::string& p) const {
  if (!exists(p)) fail("missing dataset '" + p + "'");
  try {
    if (file_.childObjType(p) != H5O_TYPE_DATASET) fail("'" + p + "' is not a dataset");
    H5::DataSet ds = file_.openDataSet(p);
    const H5T_class_t cls = ds.getTypeClass();
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("dataset '" + p + "' is not numeric");
    const hsize_t n = checked_extent(ds, p);
    std::vector<double> v(n);
    if (n) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    return v;
  } catch (const H5::Exception&) {
    fail("cannot read dataset '" + p + "'");
  }
}

H5Reader::DatasetInfo H5Reader::dataset_info(const std::string& p) const {
  if (!is_dataset(p)) fail("missing dataset '" + p + "'");
  try {
    H5::DataSet ds = file_.openDataSet(p);
    const H5T_class_t cls = ds.getTypeClass();
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("dataset '" + p + "' is not numeric");
    DatasetInfo info;
    info.size = size_t(checked_extent(ds, p));
    info.integer = cls == H5T_INTEGER;
    info.bytes = ds.getDataType().getSize();
    return info;
  } catch (const H5::Exception&) {
    fail("cannot inspect dataset '" + p + "'");
  }
}

std::vector<std::string> H5Reader::dataset_strings(const std::string& p) const {
  if (!exists(p)) fail("missing dataset '" + p + "'");
  try {
    if (file_.childObjType(p) != H5O_TYPE_DATASET) fail("'" + p + "' is not a dataset");
    H5::DataSet ds = file_.openDataSet(p);
    if (ds.getTypeClass() != H5T_STRING) fail("dataset '" + p + "' is not text");
    H5::StrType stored = ds.getStrType();
    if (stored.isVariableStr()) fail("dataset '" + p + "' is not fixed-length text");
    const size_t width = stored.getSize();
    const hsize_t n = checked_extent(ds, p);  // n * width <= the file's bytes
    std::vector<std::string> out;
    if (n) {
      std::vector<char> buffer(size_t(n) * width);
      H5::StrType type(H5::PredType::C_S1, width);
      type.setStrpad(stored.getStrpad());  // as stored, no conversion; cut at the first '\0'
      type.setCset(stored.getCset());
      ds.read(buffer.data(), type);
      out.reserve(n);
      for (size_t k = 0; k < n; ++k) {
        const char* e = &buffer[k * width];
        out.emplace_back(e, std::find(e, e + width, '\0') - e);
      }
    }
    return out;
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
    if (a.getSpace().getSimpleExtentNpoints() != 1)
      fail("attribute '" + name + "' of '" + object + "' is not a single number");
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
    if (a.getSpace().getSimpleExtentNpoints() != 1)
      fail("attribute '" + name + "' of '" + object + "' is not a single text");
    std::string v;
    a.read(a.getStrType(), v);
    return v;
  } catch (const H5::Exception&) {
    fail("cannot read attribute '" + name + "' of '" + object + "'");
  }
}

std::vector<std::string> H5Reader::attribute_names(const std::string& object) const {
  if (!exists(object)) fail("missing object '" + object + "'");
  try {
    H5::Group g;
    H5::DataSet d;
    H5::H5Object* obj = open_object(file_, object, g, d);
    std::vector<std::string> names;
    for (int i = 0, n = obj->getNumAttrs(); i < n; ++i)
      names.push_back(obj->openAttribute(unsigned(i)).getName());
    return names;
  } catch (const H5::Exception&) {
    fail("cannot list the attributes of '" + object + "'");
  }
}

std::vector<std::string> H5Reader::children(const std::string& group) const {
  if (!exists(group)) fail("missing group '" + group + "'");
  try {
    if (group != "/" && file_.childObjType(group) != H5O_TYPE_GROUP)
      fail("'" + group + "' is not a group");
    H5::Group g = file_.openGroup(group);
    std::vector<std::string> names;
    for (hsize_t i = 0, n = g.getNumObjs(); i < n; ++i) names.push_back(g.getObjnameByIdx(i));
    return names;
  } catch (const H5::Exception&) {
    fail("cannot list the members of '" + group + "'");
  }
}

}  // namespace adl::io
