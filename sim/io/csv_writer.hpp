// CSV output of the reports: a header line, then rows of fields separated by commas. A text
// field holding a comma, a quote or a line break is quoted as RFC 4180 says (a quote doubled).
// Numbers are written with fmt's shortest round-trip form, so a file is the same bytes
// whether the analysis ran in-situ or from a run file; NaN is written "nan".
#pragma once
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sim/model/errors.hpp"

namespace chainscope::sim {

class CsvWriter {
 public:
  CsvWriter() = default;
  CsvWriter(const std::filesystem::path& path, std::initializer_list<std::string_view> columns) { open(path, columns); }
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns) {
    open(path, std::vector<std::string_view>(columns.begin(), columns.end()));
  }
  ~CsvWriter() { close(); }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // Throws InputError if the file cannot be created (e.g. the folder is read-only).
  void open(const std::filesystem::path& path, std::initializer_list<std::string_view> columns) {
    open(path, std::vector<std::string_view>(columns));
  }
  void open(const std::filesystem::path& path, const std::vector<std::string_view>& columns) {
    close();
    file_ = std::fopen(path.c_str(), "wb");
    if (!file_) throw sim::InputError("cannot write " + path.string());
    path_ = path;
    bool first = true;
    for (auto c : columns) {
      if (!first) buffer_.push_back(',');
      buffer_.append(c);
      first = false;
    }
    buffer_.push_back('\n');
  }
  bool is_open() const { return file_ != nullptr; }
  const std::filesystem::path& path() const { return path_; }

  // One row; each argument is a field (numbers, strings).
  template <class... Fields>
  void row(const Fields&... fields) {
    bool first = true;
    ((append_field(fields, first)), ...);
    end_row();
  }
  // One row of as many fields as the file has columns, built at run time.
  template <class Field>
  void row_of(const std::vector<Field>& fields) {
    bool first = true;
    for (const auto& f : fields) append_field(f, first);
    end_row();
  }

  void flush() {
    if (file_ && buffer_.size()) std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    buffer_.clear();
  }
  void close() {
    if (!file_) return;
    flush();
    std::fclose(file_);
    file_ = nullptr;
  }

 private:
  void end_row() {
    buffer_.push_back('\n');
    if (buffer_.size() > (1u << 16)) flush();
  }
  template <class T>
  void append_field(const T& v, bool& first) {
    if (!first) buffer_.push_back(',');
    first = false;
    if constexpr (std::is_convertible_v<const T&, std::string_view>) {
      const std::string_view text(v);
      if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
        buffer_.append(text);
        return;
      }
      buffer_.push_back('"');
      for (const char c : text) {
        if (c == '"') buffer_.push_back('"');
        buffer_.push_back(c);
      }
      buffer_.push_back('"');
    } else {
      fmt::format_to(std::back_inserter(buffer_), "{}", v);
    }
  }

  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
  fmt::memory_buffer buffer_;
};

}  // namespace chainscope::sim
