#include "murk/server/api/message_tree.h"

#include <google/protobuf/descriptor.h>

#include <cctype>

#include "murk/server/api/request_error.h"

namespace murk::server {

namespace {

using google::protobuf::EnumValueDescriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;
using scene::Node;

[[noreturn]] void invalid(const std::string& path, const std::string& message) {
  throw RequestError(RequestError::Kind::invalid_argument, path + ": " + message);
}

std::string child_path(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string item_path(const std::string& path, int i) { return path + "[" + std::to_string(i) + "]"; }

Node number(double v) { return Node::scalar(scene::number_text(v)); }

// The file's word for an enum value: lower case, without the prefix that names
// its type (LATERAL_BOUNDARY_PERIODIC -> periodic); undefined for UNSPECIFIED.
Node enum_word(const EnumValueDescriptor* value, int number, const std::string& path) {
  if (!value) invalid(path, "unknown enum value " + std::to_string(number));
  std::string prefix;
  for (char c : value->type()->name()) {
    if (std::isupper(static_cast<unsigned char>(c)) && !prefix.empty()) prefix += '_';
    prefix += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  prefix += '_';
  std::string word = value->name();
  if (word.rfind(prefix, 0) == 0) word = word.substr(prefix.size());
  if (word == "UNSPECIFIED") return Node();
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return Node::scalar(word);
}

Node message_node(const Message& m, const std::string& path);

// One value of a field: element `i` of a repeated field, or the field (i < 0).
Node field_node(const Message& m, const FieldDescriptor* f, int i, const std::string& path) {
  const Reflection* r = m.GetReflection();
  const bool rep = i >= 0;
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE: return number(rep ? r->GetRepeatedDouble(m, f, i) : r->GetDouble(m, f));
    case FieldDescriptor::CPPTYPE_FLOAT:
      return number(double(rep ? r->GetRepeatedFloat(m, f, i) : r->GetFloat(m, f)));
    case FieldDescriptor::CPPTYPE_INT32:
      return Node::scalar(std::to_string(rep ? r->GetRepeatedInt32(m, f, i) : r->GetInt32(m, f)));
    case FieldDescriptor::CPPTYPE_INT64:
      return Node::scalar(std::to_string(rep ? r->GetRepeatedInt64(m, f, i) : r->GetInt64(m, f)));
    case FieldDescriptor::CPPTYPE_UINT32:
      return Node::scalar(std::to_string(rep ? r->GetRepeatedUInt32(m, f, i) : r->GetUInt32(m, f)));
    case FieldDescriptor::CPPTYPE_UINT64:
      return Node::scalar(std::to_string(rep ? r->GetRepeatedUInt64(m, f, i) : r->GetUInt64(m, f)));
    case FieldDescriptor::CPPTYPE_BOOL:
      return Node::scalar((rep ? r->GetRepeatedBool(m, f, i) : r->GetBool(m, f)) ? "true" : "false");
    case FieldDescriptor::CPPTYPE_STRING: return Node::scalar(rep ? r->GetRepeatedString(m, f, i) : r->GetString(m, f));
    case FieldDescriptor::CPPTYPE_ENUM: {
      const int v = rep ? r->GetRepeatedEnumValue(m, f, i) : r->GetEnumValue(m, f);
      return enum_word(f->enum_type()->FindValueByNumber(v), v, path);
    }
    case FieldDescriptor::CPPTYPE_MESSAGE:
      return message_node(rep ? r->GetRepeatedMessage(m, f, i) : r->GetMessage(m, f), path);
  }
  return Node();
}

// Whether a field is stated. Fields without presence (proto3 plain scalars)
// count when they hold a number or a truth value, or a non-empty word.
bool stated(const Message& m, const FieldDescriptor* f) {
  const Reflection* r = m.GetReflection();
  if (f->is_repeated()) return r->FieldSize(m, f) > 0;
  if (f->has_presence()) return r->HasField(m, f);
  if (f->cpp_type() == FieldDescriptor::CPPTYPE_STRING) return !r->GetString(m, f).empty();
  if (f->cpp_type() == FieldDescriptor::CPPTYPE_ENUM) return r->GetEnumValue(m, f) != 0;
  return true;
}

// Every stated field, by name, in the message's order.
Node fields_map(const Message& m, const std::string& path) {
  Node n = Node::map();
  const auto* d = m.GetDescriptor();
  for (int k = 0; k < d->field_count(); ++k) {
    const FieldDescriptor* f = d->field(k);
    if (!stated(m, f)) continue;
    const std::string p = child_path(path, f->name());
    if (const auto* oneof = f->containing_oneof(); oneof && oneof->name() == "kind") {
      // The file's `type: cable` with the cable's fields beside it.
      n.set("type", Node::scalar(f->name()));
      Node fields = fields_map(m.GetReflection()->GetMessage(m, f), path);
      if (const Node profile = fields["burial_profile"]; profile.defined()) {
        // The file's one `burial` key holds a number or a cable's profile.
        if (fields["burial"].defined()) invalid(path + ".burial_profile", "give burial or burial_profile, not both");
        fields.set("burial", profile);
        fields.remove("burial_profile");
      }
      for (const auto& e : fields.entries()) n.set(e.key, e.value);
      continue;
    }
    Node value;
    if (f->is_repeated()) {
      value = Node::sequence();
      for (int i = 0; i < m.GetReflection()->FieldSize(m, f); ++i) value.push_back(field_node(m, f, i, item_path(p, i)));
    } else {
      value = field_node(m, f, -1, p);
    }
    if (value.defined()) n.set(f->name(), std::move(value));
  }
  return n;
}

// [[nm, value], ...] from the two columns of a SpectralTable.
Node table(const Message& m, const std::string& path) {
  const auto* d = m.GetDescriptor();
  const Reflection* r = m.GetReflection();
  const FieldDescriptor* x = d->FindFieldByName("nm");
  const FieldDescriptor* y = d->FindFieldByName("values");
  const int rows = r->FieldSize(m, x);
  if (rows != r->FieldSize(m, y))
    invalid(path, "nm and values must have the same length, got " + std::to_string(rows) + " and " +
                      std::to_string(r->FieldSize(m, y)));
  Node n = Node::sequence();
  for (int i = 0; i < rows; ++i) {
    Node row = Node::sequence();
    row.push_back(number(r->GetRepeatedDouble(m, x, i)));
    row.push_back(number(r->GetRepeatedDouble(m, y, i)));
    n.push_back(std::move(row));
  }
  return n;
}

// The member that is set of a message's only oneof, or null.
const FieldDescriptor* chosen(const Message& m) {
  return m.GetReflection()->GetOneofFieldDescriptor(m, m.GetDescriptor()->oneof_decl(0));
}

// The compact forms. A `kind` oneof is the file's `type` word with the kind's
// fields beside it (fields_map); Vec3 and Point2 are lists; a spectral value is its one
// member (a list of numbers per band); a lamp spectrum a name, a table or
// {blackbody: K}; ripples carry their type word; the solver's grid is one
// count or three and its directions S<N> or {polar, azimuthal}.
Node message_node(const Message& m, const std::string& path) {
  const std::string& type = m.GetDescriptor()->name();
  if (type == "Vec3" || type == "Point2" || type == "BurialPoint") {
    Node n = Node::sequence();
    for (int k = 0; k < m.GetDescriptor()->field_count(); ++k)
      n.push_back(field_node(m, m.GetDescriptor()->field(k), -1, path));
    return n;
  }
  if (type == "SpectralTable") return table(m, path + ".table");
  if (type == "SpectralList") return fields_map(m, path)["values"];
  if (type == "SpectralValue" || type == "LampSpectrum") {
    const FieldDescriptor* f = chosen(m);
    if (!f) invalid(path, "one of its values is required");
    if (f->name() == "blackbody_kelvin") {
      Node n = Node::map();
      n.set("blackbody", field_node(m, f, -1, path));
      return n;
    }
    return field_node(m, f, -1, path);
  }
  Node n = fields_map(m, path);
  if (type == "Ripples") n.set("type", Node::scalar("ripples"));

  if (type == "SolverOptions") {
    const Node grid = n["grid"];
    if (grid.defined() && grid.size() == 1) n.set("grid", grid[0]);
    else if (grid.defined() && grid.size() != 3)
      invalid(path + ".grid", "must hold one count or three, got " + std::to_string(grid.size()));
    if (const Node sn = n["level_symmetric"]; sn.defined()) n.set("directions", Node::scalar("S" + sn.text()));
    if (const Node product = n["product"]; product.defined()) n.set("directions", product);
    n.remove("level_symmetric");
    n.remove("product");
  }
  return n;
}

}  // namespace

Node message_tree(const Message& message, const std::string& path) { return message_node(message, path); }

}  // namespace murk::server
