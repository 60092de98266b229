// Commented YAML text and its atomic write (see yaml_text.hpp).
#include "yaml_text.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "duloc/common/atomic_file.hpp"
#include "duloc/config/config_error.hpp"

namespace duloc::config {

namespace {
std::string withComment(std::string line, const std::string& comment) {
  if (!comment.empty()) {
    if (line.size() < 40) line.resize(40, ' ');
    line += "  # " + comment;
  }
  return line + '\n';
}
}  // namespace

void YamlText::comment(const std::string& text) { text_ += indent() + "# " + text + '\n'; }

void YamlText::scalar(const std::string& key, const std::string& value,
                      const std::string& comment) {
  text_ += withComment(indent() + key + ": " + value, comment);
}

void YamlText::list(const std::string& key, const std::vector<double>& values,
                    const std::string& comment) {
  std::string line = indent() + key + ": [";
  for (std::size_t i = 0; i < values.size(); ++i) line += (i > 0 ? ", " : "") + number(values[i]);
  text_ += withComment(line + "]", comment);
}

void YamlText::begin(const std::string& key, const std::string& comment) {
  text_ += withComment(indent() + key + ":", comment);
  ++depth_;
}

void YamlText::beginItem(const std::string& key, const std::string& value) {
  text_ += indent() + "- " + key + ": " + value + '\n';
  ++depth_;
}

void YamlText::end() { --depth_; }

std::string YamlText::number(double value) {
  std::string text = fmt::format("{}", value);  // shortest round-trip form
  // "1e-05" and "2" read back as numbers too, but a decimal point makes a float obvious to a
  // reader.
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

std::string YamlText::quoted(const std::string& value) {
  YAML::Emitter out;
  out << value;
  return out.c_str();
}

void writeTextFile(const std::string& path, const std::string& text) {
  try {
    files::writeFileAtomic(path, text);
  } catch (const files::FileWriteError& e) {
    throw ConfigError(e.what());
  }
}

}  // namespace duloc::config
