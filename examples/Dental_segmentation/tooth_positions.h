// The FDI number of each ground-truth tooth of an evaluation scan, where its original file keeps
// tooth positions: the wei546 MeshSegNet and the Alsheghri VTPs, whose per-face `Label` is a
// position along the arch, a missing tooth's position left out (evaluation only; used by
// evaluate_segmentation).
//
// The evaluation PLYs name their original in a header comment, `source DATASET/PATH`, relative to
// the folder of originals (`../real` next to the evaluation folder, or --positions-dir). A VTP's
// cell array `Label` (appended, base64, optionally zlib-compressed as VTK writes it) gives each
// face a position k = 1..14, in the order of the Universal numbering: an upper jaw from the
// patient's right second molar to the left one (FDI 17..11, 21..27), a lower jaw from the
// patient's left second molar to the right one (37..31, 41..47). Files with 16 positions have the
// third molars at both ends (1 = 18 / 38, 16 = 28 / 48).
#ifndef DENTAL_SEGMENTATION_EXAMPLES_TOOTH_POSITIONS_H
#define DENTAL_SEGMENTATION_EXAMPLES_TOOTH_POSITIONS_H

#include <CGAL/Dental_segmentation/Error.h>

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace tooth_positions {

inline std::string base64_decode(const char* s, std::size_t n)
{
  static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve(n / 4 * 3);
  unsigned int acc = 0;
  int bits = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    const char c = s[i];
    if(c == '=')
      break;
    const std::size_t v = alphabet.find(c);
    if(v == std::string::npos)
      continue; // whitespace
    acc = (acc << 6) | unsigned(v);
    bits += 6;
    if(bits >= 8)
    {
      bits -= 8;
      out.push_back(char((acc >> bits) & 0xFF));
    }
  }
  return out;
}

// the number of base64 characters that encode `bytes` bytes (with padding)
inline std::size_t base64_length(std::size_t bytes) { return (bytes + 2) / 3 * 4; }

// the Float32 or Float64 cell array `name` of a VTK XML PolyData file with appended base64 data (raw or
// vtkZLibDataCompressor, UInt32 headers); throws Input_error when it cannot be read
inline std::vector<double> read_vtp_float_array(const std::string& file, const std::string& name)
{
  namespace DS = CGAL::Dental_segmentation;
  std::ifstream in(file, std::ios::binary);
  if(!in)
    throw DS::Input_error(file + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string d = ss.str();
  const std::size_t appended = d.find("<AppendedData");
  if(appended == std::string::npos || d.find("encoding=\"base64\"", appended) == std::string::npos ||
     d.find("header_type=\"UInt32\"") == std::string::npos)
    throw DS::Input_error(file + ": not a VTP with base64 appended data and UInt32 headers");
  const bool compressed = d.find("vtkZLibDataCompressor") != std::string::npos;
  const std::size_t start = d.find('_', appended);
  if(start == std::string::npos)
    throw DS::Input_error(file + ": no appended data");
  std::smatch m;
  const std::string head = d.substr(0, appended);
  const std::regex array("<DataArray type=\"Float(32|64)\" Name=\"" + name + "\"[^>]*offset=\"\\s*([0-9]+)");
  if(!std::regex_search(head, m, array))
    throw DS::Input_error(file + ": no Float32 or Float64 array '" + name + "'");
  const bool doubles = m[1].str() == "64";
  const char* s = d.data() + start + 1 + std::stoul(m[2].str());
  const std::size_t left = d.size() - std::size_t(s - d.data());
  std::string bytes;
  if(!compressed)
  {
    const std::string h = base64_decode(s, std::min<std::size_t>(8, left));
    std::uint32_t size = 0;
    std::memcpy(&size, h.data(), 4);
    bytes = base64_decode(s, std::min(left, base64_length(4 + std::size_t(size)))).substr(4);
  }
  else
  {
    const std::string h0 = base64_decode(s, std::min<std::size_t>(8, left));
    std::uint32_t blocks = 0;
    std::memcpy(&blocks, h0.data(), 4);
    if(blocks == 0 || blocks > (1u << 20))
      throw DS::Input_error(file + ": bad compressed header of '" + name + "'");
    const std::size_t header_bytes = 4 * (3 + std::size_t(blocks)), header_chars = base64_length(header_bytes);
    const std::string h = base64_decode(s, std::min(left, header_chars));
    std::vector<std::uint32_t> hv(3 + blocks);
    std::memcpy(hv.data(), h.data(), header_bytes);
    std::size_t total = 0;
    for(std::uint32_t b = 0; b < blocks; ++b)
      total += hv[3 + b];
    const std::string raw = base64_decode(s + header_chars, std::min(left - header_chars, base64_length(total)));
    std::size_t at = 0;
    for(std::uint32_t b = 0; b < blocks; ++b)
    {
      uLongf size = b + 1 == blocks && hv[2] != 0 ? hv[2] : hv[1];
      std::string block(size, '\0');
      if(at + hv[3 + b] > raw.size() ||
         uncompress(reinterpret_cast<Bytef*>(&block[0]), &size, reinterpret_cast<const Bytef*>(raw.data() + at), hv[3 + b]) != Z_OK)
        throw DS::Input_error(file + ": cannot decompress '" + name + "'");
      bytes.append(block.data(), size);
      at += hv[3 + b];
    }
  }
  std::vector<double> out;
  if(doubles)
  {
    out.resize(bytes.size() / 8);
    std::memcpy(out.data(), bytes.data(), out.size() * 8);
  }
  else
  {
    std::vector<float> f(bytes.size() / 4);
    std::memcpy(f.data(), bytes.data(), f.size() * 4);
    out.assign(f.begin(), f.end());
  }
  return out;
}

// the jaw a file name says, if any: "upper", "_up", "Upper..." or "lower", "_down", "_L"
inline std::string jaw_from_name(const std::string& file)
{
  std::string n = std::filesystem::path(file).stem().string();
  const std::string lower = [&] {
    std::string x = n;
    std::transform(x.begin(), x.end(), x.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return x;
  }();
  if(lower.find("upper") != std::string::npos || std::regex_search(lower, std::regex("(^|_)up($|_)")))
    return "upper";
  if(lower.find("lower") != std::string::npos || std::regex_search(lower, std::regex("(^|_)down($|_)")) ||
     std::regex_search(n, std::regex("_L$")))
    return "lower";
  return "";
}

// FDI number of arch position k (1-based) of `count` positions (14, or 16 with third molars), jaw
// "upper" or "lower"; 0 when out of range
inline int fdi_of_position(int k, int count, const std::string& jaw)
{
  const int half = count / 2;
  if(k < 1 || k > count || (jaw != "upper" && jaw != "lower"))
    return 0;
  const bool first_half = k <= half;
  const int p = first_half ? half + 1 - k : k - half; // 1 = central incisor
  const int quadrant = jaw == "upper" ? (first_half ? 1 : 2) : (first_half ? 3 : 4);
  return 10 * quadrant + p;
}

// the original file of an evaluation PLY (its `source DATASET/PATH` comment) under `originals`,
// or "" when it names none or the file is absent
inline std::string original_file(const std::vector<std::string>& comments, const std::string& originals)
{
  for(const std::string& c : comments)
    if(c.rfind("source ", 0) == 0)
    {
      const std::filesystem::path p = std::filesystem::path(originals) / c.substr(7);
      return std::filesystem::exists(p) ? p.string() : std::string();
    }
  return std::string();
}

// originals whose labels number the teeth present in arch order although teeth are missing, so
// that a label is not the tooth's position: on each, a crown labelled as a second premolar is a
// molar (seen in renderings of the labels; its crown area is that of the molars, 1.5 to 2 times a
// premolar's), and `16_down` is a partial arch with 12 labels
inline bool positions_are_compacted(const std::string& original)
{
  static const char* const names[] = {"wei546_meshsegnet/all_sample/2_up.vtp", "wei546_meshsegnet/all_sample/7_down.vtp",
                                      "wei546_meshsegnet/all_sample/15_up.vtp", "wei546_meshsegnet/all_sample/16_down.vtp",
                                      "wei546_meshsegnet/all_sample/20_down.vtp", "wei546_meshsegnet/all_sample/23_up.vtp"};
  const std::string generic = std::filesystem::path(original).generic_string();
  for(const char* n : names)
    if(generic.size() >= std::strlen(n) && generic.compare(generic.size() - std::strlen(n), std::string::npos, n) == 0)
      return true;
  return false;
}

// ground-truth label -> FDI number, from the positions of the original file (the most frequent
// position on the label's faces); empty when the original keeps no positions
inline std::map<int, int> fdi_of_labels(const std::vector<int>& face_labels, const std::string& original,
                                        const std::string& jaw)
{
  std::map<int, int> result;
  if(original.empty() || std::filesystem::path(original).extension() != ".vtp" || jaw.empty() ||
     positions_are_compacted(original))
    return result;
  const std::vector<double> position = read_vtp_float_array(original, "Label");
  if(position.size() != face_labels.size())
    return result;
  int count = 0;
  for(double x : position)
    count = std::max(count, int(x + 0.5));
  count = count > 14 ? 16 : 14;
  std::map<int, std::map<int, std::size_t> > votes;
  for(std::size_t f = 0; f < face_labels.size(); ++f)
    if(face_labels[f] > 0)
      ++votes[face_labels[f]][int(position[f] + 0.5)];
  for(const auto& lv : votes)
  {
    const auto best = std::max_element(lv.second.begin(), lv.second.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    const int fdi = fdi_of_position(best->first, count, jaw);
    if(fdi > 0)
      result[lv.first] = fdi;
  }
  return result;
}

} // namespace tooth_positions

#endif
