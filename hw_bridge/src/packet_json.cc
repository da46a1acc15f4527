#include "csb/hw_bridge/packet_json.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "csb/hw_bridge/cassie_out.h"
#include "csb/hw_bridge/cassie_user_in.h"
#include "csb/hw_bridge/sequence_header.h"

namespace csb::hw_bridge {
namespace {

// Names of every field, written once and walked by the writer and the reader below.
template <class V, class Drive>
void VisitDrive(V& v, Drive& d) {
  v.Field("status_word", d.status_word);
  v.Field("position", d.position);
  v.Field("velocity", d.velocity);
  v.Field("torque", d.torque);
  v.Field("drive_temperature", d.drive_temperature);
  v.Field("dc_link_voltage", d.dc_link_voltage);
  v.Field("torque_limit", d.torque_limit);
  v.Field("gear_ratio", d.gear_ratio);
}

template <class V, class Encoder>
void VisitEncoder(V& v, const char* name, Encoder& e) {
  v.Begin(name);
  v.Field("position", e.position);
  v.Field("velocity", e.velocity);
  v.End();
}

template <class V, class Leg>
void VisitLeg(V& v, const char* name, Leg& leg) {
  static constexpr const char* kDriveNames[kDrivesPerLeg] = {"hip_roll_drive", "hip_yaw_drive", "hip_pitch_drive",
                                                             "knee_drive", "foot_drive"};
  v.Begin(name);
  for (int k = 0; k < kDrivesPerLeg; ++k) {
    v.Begin(kDriveNames[k]);
    VisitDrive(v, leg.drives[k]);
    v.End();
  }
  VisitEncoder(v, "shin_joint", leg.shin_joint);
  VisitEncoder(v, "tarsus_joint", leg.tarsus_joint);
  VisitEncoder(v, "foot_joint", leg.foot_joint);
  v.Field("medulla_counter", leg.medulla_counter);
  v.Field("medulla_cpu_load", leg.medulla_cpu_load);
  v.Field("reed_switch_state", leg.reed_switch_state);
  v.End();
}

template <class V, class Out>
void VisitCassieOut(V& v, Out& o) {
  v.Begin("cassie_out");
  v.Begin("target_pc");
  v.Field("ether_cat_status", o.target_pc.ether_cat_status);
  v.Field("ether_cat_notifications", o.target_pc.ether_cat_notifications);
  v.Field("task_execution_time", o.target_pc.task_execution_time);
  v.Field("overload_counter", o.target_pc.overload_counter);
  v.Field("cpu_temperature", o.target_pc.cpu_temperature);
  v.End();
  v.Begin("battery");
  v.Field("data_good", o.battery.data_good);
  v.Field("state_of_charge", o.battery.state_of_charge);
  v.Field("voltage", o.battery.voltage);
  v.Field("current", o.battery.current);
  v.Field("temperature", o.battery.temperature);
  v.End();
  v.Begin("radio");
  v.Field("radio_receiver_signal_good", o.radio.radio_receiver_signal_good);
  v.Field("receiver_medulla_signal_good", o.radio.receiver_medulla_signal_good);
  v.Field("channel", o.radio.channel);
  v.End();
  v.Begin("vector_nav");
  v.Field("data_good", o.vector_nav.data_good);
  v.Field("vpe_status", o.vector_nav.vpe_status);
  v.Field("pressure", o.vector_nav.pressure);
  v.Field("temperature", o.vector_nav.temperature);
  v.Field("magnetic_field", o.vector_nav.magnetic_field);
  v.Field("angular_velocity", o.vector_nav.angular_velocity);
  v.Field("linear_acceleration", o.vector_nav.linear_acceleration);
  v.Field("orientation", o.vector_nav.orientation);
  v.End();
  v.Begin("pelvis");
  v.Field("medulla_counter", o.pelvis.medulla_counter);
  v.Field("medulla_cpu_load", o.pelvis.medulla_cpu_load);
  v.Field("bleeder_state", o.pelvis.bleeder_state);
  v.Field("left_reed_switch_state", o.pelvis.left_reed_switch_state);
  v.Field("right_reed_switch_state", o.pelvis.right_reed_switch_state);
  v.Field("vtm_temperature", o.pelvis.vtm_temperature);
  v.End();
  VisitLeg(v, "left_leg", o.left_leg);
  VisitLeg(v, "right_leg", o.right_leg);
  v.Field("is_calibrated", o.is_calibrated);
  v.Field("messages", o.messages);
  v.End();
}

template <class V, class In>
void VisitCassieUserIn(V& v, In& in) {
  v.Begin("cassie_user_in");
  v.Field("torque", in.torque);
  v.Field("telemetry", in.telemetry);
  v.End();
}

template <class V, class Header>
void VisitHeader(V& v, Header& h) {
  v.Begin("header");
  v.Field("seq", h[0]);
  v.Field("seq_received", h[1]);
  v.End();
}

template <class T>
struct IsArray : std::false_type {};
template <class T, size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

class JsonWriter {
 public:
  JsonWriter() { out_ << "{"; }
  std::string Finish() {
    out_ << "\n}\n";
    return out_.str();
  }
  void Begin(const char* name) {
    Key(name);
    out_ << "{";
    first_ = true;
    ++depth_;
  }
  void End() {
    --depth_;
    out_ << "\n" << std::string(2 * depth_ + 2, ' ') << "}";
    first_ = false;
  }
  template <class T>
  void Field(const char* name, const T& value) {
    Key(name);
    if constexpr (IsArray<T>::value) {
      out_ << "[";
      for (size_t i = 0; i < value.size(); ++i) {
        if (i) out_ << ", ";
        Scalar(value[i]);
      }
      out_ << "]";
    } else {
      Scalar(value);
    }
  }

 private:
  void Key(const char* name) {
    out_ << (first_ ? "" : ",") << "\n" << std::string(2 * depth_ + 2, ' ') << "\"" << name << "\": ";
    first_ = false;
  }
  void Scalar(float v) {
    if (std::isnan(v)) {
      out_ << "\"nan\"";
    } else if (std::isinf(v)) {
      out_ << (v > 0 ? "\"inf\"" : "\"-inf\"");
    } else {
      out_.precision(std::numeric_limits<float>::max_digits10);  // exact float round trip
      out_ << v;
    }
  }
  template <class I>
  void Scalar(I v) {
    out_ << static_cast<long long>(v);
  }

  std::ostringstream out_;
  bool first_ = true;
  int depth_ = 0;
};

// Reads the fields the visitors name and refuses any other member of an object, so that a misspelt field is an
// error naming it rather than a value silently left at zero.
class JsonReader {
 public:
  explicit JsonReader(const YAML::Node& root) {
    stack_.push_back(root);
    read_.emplace_back();
  }
  void Begin(const char* name) {
    path_.push_back(name);
    stack_.push_back(Child(name));
    read_.emplace_back();
    if (!stack_.back().IsMap()) Fail("is not an object");
  }
  void End() {
    RefuseUnread();
    stack_.pop_back();
    read_.pop_back();
    path_.pop_back();
  }
  // The top level, once every field was read.
  void Finish() { RefuseUnread(); }
  template <class T>
  void Field(const char* name, T& value) {
    path_.push_back(name);
    const YAML::Node node = Child(name);
    if constexpr (IsArray<T>::value) {
      if (!node.IsSequence() || node.size() != value.size())
        Fail("must be an array of " + std::to_string(value.size()));
      for (size_t i = 0; i < value.size(); ++i) Scalar(node[i], value[i]);
    } else {
      Scalar(node, value);
    }
    path_.pop_back();
  }

 private:
  YAML::Node Child(const char* name) {
    const YAML::Node node = stack_.back()[name];
    if (!node) Fail("is missing");
    read_.back().insert(name);
    return node;
  }
  void RefuseUnread() {
    for (const auto& member : stack_.back()) {
      const std::string key = member.first.as<std::string>();
      if (read_.back().count(key) == 0) {
        path_.push_back(key);
        Fail("is not a field of the format");
      }
    }
  }
  [[noreturn]] void Fail(const std::string& what) {
    std::string path;
    for (const std::string& p : path_) path += (path.empty() ? "" : ".") + p;
    throw std::runtime_error("field '" + path + "' " + what);
  }
  void Scalar(const YAML::Node& node, float& v) {
    const std::string text = node.as<std::string>();
    if (text == "nan") {
      v = std::numeric_limits<float>::quiet_NaN();
    } else if (text == "inf" || text == "-inf") {
      v = (text[0] == '-' ? -1.f : 1.f) * std::numeric_limits<float>::infinity();
    } else {
      v = static_cast<float>(node.as<double>());
    }
  }
  template <class I>
  void Scalar(const YAML::Node& node, I& v) {
    const long long x = node.as<long long>();
    if (x < static_cast<long long>(std::numeric_limits<I>::min()) ||
        x > static_cast<long long>(std::numeric_limits<I>::max()))
      Fail("value " + std::to_string(x) + " does not fit its wire type");
    v = static_cast<I>(x);
  }

  std::vector<YAML::Node> stack_;
  std::vector<std::set<std::string>> read_;  // the members read so far, one set per open object
  std::vector<std::string> path_;
};

}  // namespace

bool DatagramToJson(const uint8_t* data, size_t size, std::string* json, std::string* error) {
  if (size != kHeaderSize + kCassieOutSize && size != kHeaderSize + kCassieUserInSize) {
    *error = "a datagram of " + std::to_string(size) + " bytes is neither cassie_out (" +
             std::to_string(kHeaderSize + kCassieOutSize) + ") nor cassie_user_in (" +
             std::to_string(kHeaderSize + kCassieUserInSize) + ")";
    return false;
  }
  // Read only once the size is known to hold the header.
  std::array<uint8_t, kHeaderSize> header = {data[0], data[1]};
  JsonWriter writer;
  if (size == kHeaderSize + kCassieOutSize) {
    CassieOut out;
    UnpackCassieOut(data + kHeaderSize, &out);
    VisitHeader(writer, header);
    VisitCassieOut(writer, out);
  } else {
    CassieUserIn in;
    UnpackCassieUserIn(data + kHeaderSize, &in);
    VisitHeader(writer, header);
    VisitCassieUserIn(writer, in);
  }
  *json = writer.Finish();
  return true;
}

bool JsonToDatagram(const std::string& json, std::vector<uint8_t>* datagram, std::string* error) {
  try {
    const YAML::Node root = YAML::Load(json);
    if (!root.IsMap()) throw std::runtime_error("the document is not a JSON object");
    JsonReader reader(root);
    std::array<uint8_t, kHeaderSize> header{};
    VisitHeader(reader, header);
    if (root["cassie_out"]) {
      CassieOut out;
      VisitCassieOut(reader, out);
      datagram->assign(kHeaderSize + kCassieOutSize, 0);
      PackCassieOut(out, datagram->data() + kHeaderSize);
    } else if (root["cassie_user_in"]) {
      CassieUserIn in;
      VisitCassieUserIn(reader, in);
      datagram->assign(kHeaderSize + kCassieUserInSize, 0);
      PackCassieUserIn(in, datagram->data() + kHeaderSize);
    } else {
      throw std::runtime_error("neither 'cassie_out' nor 'cassie_user_in' is present");
    }
    reader.Finish();
    (*datagram)[0] = header[0];
    (*datagram)[1] = header[1];
    return true;
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
}

}  // namespace csb::hw_bridge
