#include "sim/export_vtp.hpp"

#include <pugixml.hpp>

#include <cmath>
#include <cstring>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace rootdem {

namespace fs = std::filesystem;

namespace {

constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64(const std::vector<unsigned char>& in) {
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t(in[i]) << 16) | (std::uint32_t(in[i + 1]) << 8) | in[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += kBase64[(v >> s) & 63];
  }
  if (i < in.size()) {
    std::uint32_t v = std::uint32_t(in[i]) << 16;
    if (i + 1 < in.size()) v |= std::uint32_t(in[i + 1]) << 8;
    out += kBase64[(v >> 18) & 63];
    out += kBase64[(v >> 12) & 63];
    out += i + 1 < in.size() ? kBase64[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// Decodes base64, skipping white space; returns false on any other character or bad padding.
bool unbase64(std::string_view text, std::vector<unsigned char>& out) {
  out.clear();
  std::uint32_t acc = 0;
  int bits = 0, pad = 0;
  for (char c : text) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    int v;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    else if (c == '=') { ++pad; continue; }
    else return false;
    if (pad) return false;  // data after padding
    acc = (acc << 6) | std::uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xff));
    }
  }
  return pad <= 2;
}

template <class T>
const char* vtk_type();
template <> const char* vtk_type<double>() { return "Float64"; }
template <> const char* vtk_type<float>() { return "Float32"; }
template <> const char* vtk_type<std::uint8_t>() { return "UInt8"; }
template <> const char* vtk_type<std::int64_t>() { return "Int64"; }

template <class T>
void add_array(pugi::xml_node parent, const char* name, int components, const std::vector<T>& values) {
  pugi::xml_node a = parent.append_child("DataArray");
  a.append_attribute("type") = vtk_type<T>();
  if (name) a.append_attribute("Name") = name;
  if (components != 1) a.append_attribute("NumberOfComponents") = components;
  a.append_attribute("format") = "binary";
  const std::uint64_t bytes = values.size() * sizeof(T);
  std::vector<unsigned char> raw(sizeof bytes + bytes);
  std::memcpy(raw.data(), &bytes, sizeof bytes);
  if (bytes) std::memcpy(raw.data() + sizeof bytes, values.data(), bytes);
  a.append_child(pugi::node_pcdata).set_value(base64(raw).c_str());
}

// The XML declaration and the VTKFile element of a file of `type` in format `version`; returns the
// VTKFile element. Every file written here is little-endian.
pugi::xml_node start_vtk_file(pugi::xml_document& doc, const char* type, const char* version) {
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  pugi::xml_node root = doc.append_child("VTKFile");
  root.append_attribute("type") = type;
  root.append_attribute("version") = version;
  root.append_attribute("byte_order") = "LittleEndian";
  return root;
}

std::string save(const pugi::xml_document& doc) {
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

[[noreturn]] void fail(const fs::path& path, const std::string& what) { throw InputError(path.string() + ": " + what); }

pugi::xml_document load(const fs::path& path, const char* type) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_file(path.c_str());
  if (!ok) fail(path, std::string("not XML (") + ok.description() + " at byte " + std::to_string(ok.offset) + ")");
  const pugi::xml_node root = doc.child("VTKFile");
  if (!root) fail(path, "no VTKFile element");
  if (std::string(root.attribute("type").value()) != type)
    fail(path, std::string("VTKFile type '") + root.attribute("type").value() + "', expected " + type);
  const std::string order = root.attribute("byte_order").value();
  if (!order.empty() && order != "LittleEndian") fail(path, "byte_order " + order + ", allowed LittleEndian");
  if (root.attribute("compressor")) fail(path, "compressed arrays are not read");
  return doc;
}

template <class T>
void widen(const unsigned char* p, std::size_t n, std::vector<double>& out) {
  for (std::size_t i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, p + i * sizeof(T), sizeof(T));
    out.push_back(static_cast<double>(v));
  }
}

VtpArray read_array(const fs::path& path, pugi::xml_node a, std::size_t tuples, int header_bytes) {
  VtpArray out;
  out.type = a.attribute("type").value();
  out.components = a.attribute("NumberOfComponents").as_int(1);
  const std::string name = a.attribute("Name").value();
  const std::string where = "DataArray '" + name + "'";
  if (out.components < 1 || out.components > 16) fail(path, where + ": NumberOfComponents out of range 1-16");
  const std::size_t expected = tuples * std::size_t(out.components);
  const std::string format = a.attribute("format").value();
  std::size_t size = 0;
  if (out.type == "Float64" || out.type == "Int64" || out.type == "UInt64") size = 8;
  else if (out.type == "Float32" || out.type == "Int32" || out.type == "UInt32") size = 4;
  else if (out.type == "Int16" || out.type == "UInt16") size = 2;
  else if (out.type == "Int8" || out.type == "UInt8") size = 1;
  else fail(path, where + ": type '" + out.type + "' is not a VTK type");
  if (format == "ascii") {
    std::istringstream in(a.child_value());
    double v;
    while (in >> v) out.values.push_back(v);
    if (!in.eof()) fail(path, where + ": ascii value that is not a number");
  } else if (format == "binary") {
    std::vector<unsigned char> raw;
    if (!unbase64(a.child_value(), raw)) fail(path, where + ": binary content is not base64");
    if (raw.size() < std::size_t(header_bytes)) fail(path, where + ": binary content shorter than its header");
    std::uint64_t bytes = 0;
    if (header_bytes == 8) {
      std::memcpy(&bytes, raw.data(), 8);
    } else {
      std::uint32_t b32;
      std::memcpy(&b32, raw.data(), 4);
      bytes = b32;
    }
    if (bytes != raw.size() - std::size_t(header_bytes))
      fail(path, where + ": header says " + std::to_string(bytes) + " bytes, data has " +
                     std::to_string(raw.size() - std::size_t(header_bytes)));
    if (bytes % size) fail(path, where + ": byte count not a multiple of the value size");
    const unsigned char* p = raw.data() + header_bytes;
    const std::size_t n = bytes / size;
    out.values.reserve(n);
    if (out.type == "Float64") widen<double>(p, n, out.values);
    else if (out.type == "Float32") widen<float>(p, n, out.values);
    else if (out.type == "Int64") widen<std::int64_t>(p, n, out.values);
    else if (out.type == "UInt64") widen<std::uint64_t>(p, n, out.values);
    else if (out.type == "Int32") widen<std::int32_t>(p, n, out.values);
    else if (out.type == "UInt32") widen<std::uint32_t>(p, n, out.values);
    else if (out.type == "Int16") widen<std::int16_t>(p, n, out.values);
    else if (out.type == "UInt16") widen<std::uint16_t>(p, n, out.values);
    else if (out.type == "Int8") widen<std::int8_t>(p, n, out.values);
    else widen<std::uint8_t>(p, n, out.values);
  } else {
    fail(path, where + ": format '" + format + "', allowed ascii or binary (appended data is not read)");
  }
  if (out.values.size() != expected)
    fail(path, where + ": " + std::to_string(out.values.size()) + " values, expected " + std::to_string(expected));
  return out;
}

std::map<std::string, VtpArray> read_arrays(const fs::path& path, pugi::xml_node parent, std::size_t tuples,
                                            int header_bytes, bool tuples_from_attribute) {
  std::map<std::string, VtpArray> out;
  for (pugi::xml_node a : parent.children("DataArray")) {
    const std::string name = a.attribute("Name").value();
    if (name.empty()) fail(path, std::string(parent.name()) + ": DataArray without a Name");
    const std::size_t n = tuples_from_attribute ? a.attribute("NumberOfTuples").as_ullong(0) : tuples;
    if (!out.emplace(name, read_array(path, a, n, header_bytes)).second)
      fail(path, std::string(parent.name()) + ": two arrays named '" + name + "'");
  }
  return out;
}

}  // namespace

void write_vtp(const Snapshot& s, const fs::path& path) {
  const std::size_t n = s.disks.size();
  std::vector<double> xyz, radius, mass;
  std::vector<float> velocity, spin;
  std::vector<std::uint8_t> kind, layer, size_class;
  const auto add_point = [&](double x, double y, double r, double m, float vx, float vy, float w, std::uint8_t k,
                             std::uint8_t l, std::uint8_t c) {
    xyz.insert(xyz.end(), {x, y, 0.0});
    radius.push_back(r);
    mass.push_back(m);
    velocity.insert(velocity.end(), {vx, vy, 0.0f});
    spin.push_back(w);
    kind.push_back(k);
    layer.push_back(l);
    size_class.push_back(c);
  };
  for (const auto& d : s.disks)
    add_point(d.x_mm, d.y_mm, d.radius_mm, d.mass_kg, d.vx_mm_s, d.vy_mm_s, d.spin_rad_s,
              static_cast<std::uint8_t>(d.kind), d.layer, d.size_class);
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<float> normal, shear;
  std::vector<std::uint8_t> contact_kind;
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const SnapshotContact& c = s.contacts[k];
    const bool wall = c.kind == ContactKind::Wall;
    if (c.a >= n || (wall ? c.b >= 4 : c.b >= n))
      throw InputError("snapshot contact " + std::to_string(k) + " out of range: cannot write " + path.string());
    std::int64_t other = c.b;
    if (wall) {
      const SnapshotDisk& d = s.disks[c.a];
      const double x = c.b == 0 ? 0.0 : c.b == 1 ? s.box_width_mm : d.x_mm;
      const double y = c.b == 2 ? 0.0 : c.b == 3 ? s.box_height_mm : d.y_mm;
      other = static_cast<std::int64_t>(radius.size());
      add_point(x, y, 0.0, 0.0, 0, 0, 0, 2, 0, 0);
    }
    connectivity.insert(connectivity.end(), {static_cast<std::int64_t>(c.a), other});
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    normal.push_back(c.normal_N);
    shear.push_back(c.shear_N);
    contact_kind.push_back(static_cast<std::uint8_t>(c.kind));
  }

  pugi::xml_document doc;
  pugi::xml_node root = start_vtk_file(doc, "PolyData", "1.0");
  root.append_attribute("header_type") = "UInt64";
  pugi::xml_node poly = root.append_child("PolyData");
  pugi::xml_node field = poly.append_child("FieldData");
  for (const auto& [name, value] : {std::pair<const char*, double>{"TimeValue", s.t_sim_s}, {"t_exp_h", s.t_exp_h}}) {
    add_array(field, name, 1, std::vector<double>{value});
    field.last_child().append_attribute("NumberOfTuples") = 1;
  }
  pugi::xml_node piece = poly.append_child("Piece");
  piece.append_attribute("NumberOfPoints") = static_cast<unsigned long long>(radius.size());
  piece.append_attribute("NumberOfVerts") = 0;
  piece.append_attribute("NumberOfLines") = static_cast<unsigned long long>(normal.size());
  piece.append_attribute("NumberOfStrips") = 0;
  piece.append_attribute("NumberOfPolys") = 0;
  pugi::xml_node pd = piece.append_child("PointData");
  pd.append_attribute("Scalars") = "radius_mm";
  pd.append_attribute("Vectors") = "velocity_mm_s";
  add_array(pd, "radius_mm", 1, radius);
  add_array(pd, "velocity_mm_s", 3, velocity);
  add_array(pd, "spin_rad_s", 1, spin);
  add_array(pd, "mass_kg", 1, mass);
  add_array(pd, "kind", 1, kind);
  add_array(pd, "layer", 1, layer);
  add_array(pd, "size_class", 1, size_class);
  pugi::xml_node cd = piece.append_child("CellData");
  cd.append_attribute("Scalars") = "normal_N";
  add_array(cd, "normal_N", 1, normal);
  add_array(cd, "shear_N", 1, shear);
  add_array(cd, "contact_kind", 1, contact_kind);
  add_array(piece.append_child("Points"), "Points", 3, xyz);
  pugi::xml_node lines = piece.append_child("Lines");
  add_array(lines, "connectivity", 1, connectivity);
  add_array(lines, "offsets", 1, offsets);
  write_file_atomic(path, save(doc));
}

void write_pvd(const std::vector<PvdEntry>& entries, const fs::path& path) {
  pugi::xml_document doc;
  pugi::xml_node root = start_vtk_file(doc, "Collection", "0.1");
  pugi::xml_node collection = root.append_child("Collection");
  for (const auto& e : entries) {
    pugi::xml_node d = collection.append_child("DataSet");
    d.append_attribute("timestep") = e.time_s;
    d.append_attribute("group") = "";
    d.append_attribute("part") = 0;
    d.append_attribute("file") = e.file.c_str();
  }
  write_file_atomic(path, save(doc));
}

VtpPolyData read_vtp(const fs::path& path) {
  const pugi::xml_document doc = load(path, "PolyData");
  const pugi::xml_node root = doc.child("VTKFile");
  const std::string header = root.attribute("header_type").value();
  if (!header.empty() && header != "UInt32" && header != "UInt64")
    fail(path, "header_type " + header + ", allowed UInt32 or UInt64");
  const int header_bytes = header == "UInt64" ? 8 : 4;
  const pugi::xml_node poly = root.child("PolyData");
  if (!poly) fail(path, "no PolyData element");
  const pugi::xml_node piece = poly.child("Piece");
  if (!piece) fail(path, "no Piece element");
  if (piece.next_sibling("Piece")) fail(path, "more than one Piece (not written by rootdem)");
  VtpPolyData out;
  out.points = piece.attribute("NumberOfPoints").as_ullong(0);
  out.lines = piece.attribute("NumberOfLines").as_ullong(0);
  if (!piece.attribute("NumberOfPoints")) fail(path, "Piece without NumberOfPoints");
  for (const char* empty : {"NumberOfVerts", "NumberOfStrips", "NumberOfPolys"})
    if (piece.attribute(empty).as_ullong(0) != 0) fail(path, std::string(empty) + " > 0 is not read");
  if (const pugi::xml_node f = poly.child("FieldData")) out.field_data = read_arrays(path, f, 0, header_bytes, true);
  out.point_data = read_arrays(path, piece.child("PointData"), out.points, header_bytes, false);
  out.cell_data = read_arrays(path, piece.child("CellData"), out.lines, header_bytes, false);
  const pugi::xml_node points = piece.child("Points");
  if (!points || !points.child("DataArray")) fail(path, "no Points array");
  const VtpArray xyz = read_array(path, points.child("DataArray"), out.points, header_bytes);
  if (xyz.components != 3) fail(path, "Points with " + std::to_string(xyz.components) + " components, expected 3");
  out.point_xyz = xyz.values;
  if (out.lines > 0) {
    const pugi::xml_node lines = piece.child("Lines");
    if (!lines) fail(path, "NumberOfLines > 0 but no Lines element");
    const pugi::xml_node conn = lines.find_child_by_attribute("DataArray", "Name", "connectivity");
    const pugi::xml_node offs = lines.find_child_by_attribute("DataArray", "Name", "offsets");
    if (!conn || !offs) fail(path, "Lines without connectivity and offsets arrays");
    const VtpArray o = read_array(path, offs, out.lines, header_bytes);
    for (double v : o.values) out.offsets.push_back(static_cast<std::int64_t>(v));
    std::int64_t last = 0;
    for (auto v : out.offsets) {
      if (v < last + 2) fail(path, "Lines offsets must rise by at least 2 (a line has two points)");
      last = v;
    }
    const VtpArray c = read_array(path, conn, static_cast<std::size_t>(out.offsets.back()), header_bytes);
    for (double v : c.values) {
      if (v < 0 || v >= double(out.points)) fail(path, "Lines connectivity refers to a point that does not exist");
      out.connectivity.push_back(static_cast<std::int64_t>(v));
    }
  }
  return out;
}

std::vector<PvdEntry> read_pvd(const fs::path& path) {
  const pugi::xml_document doc = load(path, "Collection");
  const pugi::xml_node collection = doc.child("VTKFile").child("Collection");
  if (!collection) fail(path, "no Collection element");
  std::vector<PvdEntry> out;
  for (pugi::xml_node d : collection.children("DataSet")) {
    if (!d.attribute("file") || !d.attribute("timestep")) fail(path, "DataSet without file and timestep");
    const double t = d.attribute("timestep").as_double();
    if (!std::isfinite(t)) fail(path, "non-finite timestep");
    out.push_back({t, d.attribute("file").value()});
  }
  return out;
}

}  // namespace rootdem
