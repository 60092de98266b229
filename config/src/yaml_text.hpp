// Writing a configuration file as commented YAML text (every key with its unit), and putting it
// in place with write-then-rename. Private to duloc_config.
#pragma once

#include <string>
#include <vector>

namespace duloc::config {

class YamlText {
 public:
  /// A `# ...` line at the current indentation.
  void comment(const std::string& text);
  /// `key: value  # comment`; value is written as given (see number(), quoted()).
  void scalar(const std::string& key, const std::string& value, const std::string& comment = "");
  /// `key: [a, b, c]  # comment`
  void list(const std::string& key, const std::vector<double>& values,
            const std::string& comment = "");
  /// `key:  # comment`, then the keys until end() indented below it.
  void begin(const std::string& key, const std::string& comment = "");
  /// `- key: value`: the first key of a list item, the item's other keys follow indented.
  void beginItem(const std::string& key, const std::string& value);
  void end();
  void blank() { text_ += '\n'; }

  const std::string& str() const { return text_; }

  /// The shortest text that reads back as exactly `value`.
  static std::string number(double value);
  /// A YAML string scalar (quoted when it needs to be).
  static std::string quoted(const std::string& value);

 private:
  std::string indent() const { return std::string(2 * depth_, ' '); }
  std::string text_;
  int depth_ = 0;
};

/// Replaces `path` with `text` atomically (files::writeFileAtomic), so a reader sees the old file
/// or the new one, never a part. Throws ConfigError naming the path.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace duloc::config
