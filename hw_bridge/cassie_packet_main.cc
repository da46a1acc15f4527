// cassie_packet: a captured robot datagram (binary) to readable JSON, and JSON back to a datagram.
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <csb/parse_flags.h>
#include "csb/hw_bridge/packet_json.h"

namespace {

bool ReadFile(const std::string& path, std::string* contents) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  contents->assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  return true;
}

bool WriteOutput(const std::string& path, const char* data, size_t size) {
  if (path.empty() || path == "-") {
    std::cout.write(data, static_cast<std::streamsize>(size));
    return static_cast<bool>(std::cout);
  }
  std::ofstream file(path, std::ios::binary);
  file.write(data, static_cast<std::streamsize>(size));
  return static_cast<bool>(file);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Decode a Cassie UDP datagram (699-byte cassie_out or 60-byte cassie_user_in) to JSON, or encode"};
  app.require_subcommand(1);
  std::string input;
  std::string output;
  CLI::App* decode = app.add_subcommand("decode", "binary datagram -> JSON");
  decode->add_option("input", input, "datagram file")->required()->check(CLI::ExistingFile);
  decode->add_option("-o,--output", output, "JSON file (default stdout)");
  CLI::App* encode = app.add_subcommand("encode", "JSON -> binary datagram");
  encode->add_option("input", input, "JSON file")->required()->check(CLI::ExistingFile);
  encode->add_option("-o,--output", output, "datagram file")->required();
  if (const int rc = csb::ParseFlags(app, argc, argv); rc >= 0) return rc;

  std::string contents;
  if (!ReadFile(input, &contents)) {
    std::cerr << "cassie_packet: cannot read '" << input << "'\n";
    return 1;
  }
  std::string error;
  if (decode->parsed()) {
    std::string json;
    if (!csb::hw_bridge::DatagramToJson(reinterpret_cast<const uint8_t*>(contents.data()), contents.size(), &json,
                                        &error)) {
      std::cerr << "cassie_packet: " << input << ": " << error << "\n";
      return 1;
    }
    return WriteOutput(output, json.data(), json.size()) ? 0 : 1;
  }
  std::vector<uint8_t> datagram;
  if (!csb::hw_bridge::JsonToDatagram(contents, &datagram, &error)) {
    std::cerr << "cassie_packet: " << input << ": " << error << "\n";
    return 1;
  }
  return WriteOutput(output, reinterpret_cast<const char*>(datagram.data()), datagram.size()) ? 0 : 1;
}
