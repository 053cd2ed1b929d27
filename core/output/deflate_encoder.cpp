#include "core/output/deflate_encoder.h"

#include <emmintrin.h>
#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

#include "core/common/error.h"

namespace skyrender {
namespace {

// ---- the format's tables (RFC 1951, 3.2.5) ------------------------------------------------------
constexpr int kLitLenSymbols = 286, kDistSymbols = 30, kCodeLenSymbols = 19;
constexpr int kEndOfBlock = 256;
constexpr int kMinMatch = 4, kMaxMatch = 258;
constexpr int kMaxCodeBits = 15, kMaxCodeLenBits = 7;
// Input bytes per block: large enough that a block's code table (~60-90 bytes) is noise, and at
// most what one stored block holds (a block that does not shrink costs 5 bytes). Blocks of 16 KiB,
// or an EXR block's two halves (low and high bytes) coded apart, made the frames' files larger.
constexpr std::size_t kBlockBytes = 65535;

constexpr std::uint16_t kLengthBase[29] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::uint8_t kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::uint16_t kDistBase[30] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::uint8_t kDistExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
constexpr std::uint8_t kCodeLenOrder[kCodeLenSymbols] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};

// A match length's symbol (257-285) less 257, for lengths 0-258.
struct LengthSymbols {
  std::array<std::uint8_t, kMaxMatch + 1> symbol{};
  LengthSymbols() {
    for (int s = 0; s < 29; ++s)
      for (int l = kLengthBase[s]; l < (s == 28 ? 259 : kLengthBase[s + 1]); ++l) symbol[l] = static_cast<std::uint8_t>(s);
  }
};
const LengthSymbols& length_symbols() {
  static const LengthSymbols t;
  return t;
}

int distance_symbol(std::uint32_t d) {
  int s = 29;
  while (kDistBase[s] > d) --s;
  return s;
}

// ---- Huffman code lengths --------------------------------------------------------------------
// Optimal lengths for `freq` (Huffman's construction, two queues over the symbols sorted by
// frequency), then limited to `limit` bits by moving leaves up (the JPEG standard's Annex K.3
// adjustment, which keeps the code complete), then given to the symbols in frequency order. A
// code with one used symbol gets a second of length 1, so that every code is complete.
void code_lengths(const std::uint32_t* freq, int n, int limit, std::uint8_t* lengths) {
  std::fill(lengths, lengths + n, std::uint8_t{0});
  std::array<int, kLitLenSymbols> sorted{};
  int used = 0;
  for (int s = 0; s < n; ++s)
    if (freq[s] > 0) sorted[used++] = s;
  if (used == 0) return;
  if (used == 1) {
    lengths[sorted[0]] = 1;
    lengths[sorted[0] == 0 ? 1 : 0] = 1;
    return;
  }
  std::stable_sort(sorted.begin(), sorted.begin() + used, [&](int a, int b) { return freq[a] < freq[b]; });
  // Nodes 0..used-1 are the leaves (in sorted order), used.. the internal ones, made in order.
  std::array<std::uint64_t, 2 * kLitLenSymbols> weight{};
  std::array<int, 2 * kLitLenSymbols> parent{};
  for (int i = 0; i < used; ++i) weight[i] = freq[sorted[i]];
  int leaf = 0, inner = used, made = used;
  const auto take = [&] { return (leaf < used && (inner >= made || weight[leaf] <= weight[inner])) ? leaf++ : inner++; };
  for (int k = 0; k < used - 1; ++k) {
    const int a = take(), b = take();
    weight[made] = weight[a] + weight[b];
    parent[a] = parent[b] = made;
    ++made;
  }
  // Depths: the root (the last node made) at 0, each node one below its parent (made later).
  std::array<int, 2 * kLitLenSymbols> depth{};
  depth[made - 1] = 0;
  for (int i = made - 2; i >= 0; --i) depth[i] = depth[parent[i]] + 1;
  std::array<int, 2 * kLitLenSymbols> count{};  // codes of each length
  int longest = 0;
  for (int i = 0; i < used; ++i) ++count[depth[i]], longest = std::max(longest, depth[i]);
  for (int i = longest; i > limit; --i) {
    while (count[i] > 0) {
      int j = i - 2;
      while (count[j] == 0) --j;
      count[i] -= 2;
      count[i - 1] += 1;
      count[j + 1] += 2;
      count[j] -= 1;
    }
  }
  // The most frequent symbols (the end of `sorted`) get the shortest codes.
  int at = used - 1;
  for (int len = 1; len <= limit; ++len)
    for (int k = 0; k < count[len]; ++k) lengths[sorted[at--]] = static_cast<std::uint8_t>(len);
}

// Canonical codes (RFC 1951, 3.2.2), bit-reversed: deflate sends a code's top bit first into a
// stream that is filled from each byte's lowest bit.
void canonical_codes(const std::uint8_t* lengths, int n, std::uint16_t* codes) {
  std::array<int, kMaxCodeBits + 2> count{}, next{};
  for (int s = 0; s < n; ++s) ++count[lengths[s]];
  count[0] = 0;
  for (int len = 1, code = 0; len <= kMaxCodeBits; ++len) {
    code = (code + count[len - 1]) << 1;
    next[len] = code;
  }
  for (int s = 0; s < n; ++s) {
    const int len = lengths[s];
    if (len == 0) {
      codes[s] = 0;
      continue;
    }
    std::uint32_t c = static_cast<std::uint32_t>(next[len]++), r = 0;
    for (int b = 0; b < len; ++b, c >>= 1) r = (r << 1) | (c & 1u);
    codes[s] = static_cast<std::uint16_t>(r);
  }
}

// ---- the bit stream --------------------------------------------------------------------------
// Bits are gathered in a 64-bit word, the first lowest; flush() stores all eight bytes and steps
// over the whole ones, without a branch. Callers put at most 56 bits between flushes.
class BitWriter {
 public:
  explicit BitWriter(std::vector<std::uint8_t>& out) : out_(out), at_(out.size()) {}
  // Room for `bytes` more (and the eight of the last flush).
  void reserve_more(std::size_t bytes) {
    if (out_.size() < at_ + bytes + 16) out_.resize(std::max(at_ + bytes + 16, 2 * out_.size()));
  }
  void put(std::uint64_t bits, int n) {
    acc_ |= bits << count_;
    count_ += n;
  }
  void flush() {
    std::memcpy(out_.data() + at_, &acc_, 8);
    at_ += static_cast<std::size_t>(count_ >> 3);
    acc_ >>= count_ & 56;  // count_ < 64
    count_ &= 7;
  }
  // Pads to a byte boundary with zero bits.
  void align() {
    flush();
    if (count_ > 0) ++at_;
    acc_ = 0, count_ = 0;
  }
  void bytes(const std::uint8_t* p, std::size_t n) {
    if (n == 0) return;  // p may be null then (an empty input's data()), which memcpy must not get
    std::memcpy(out_.data() + at_, p, n);
    at_ += n;
  }
  void finish() { out_.resize(at_); }

 private:
  std::vector<std::uint8_t>& out_;
  std::size_t at_;
  std::uint64_t acc_ = 0;
  int count_ = 0;
};
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the bit writer stores the accumulator's low bytes first");

std::size_t match_length(const std::uint8_t* a, const std::uint8_t* b, std::size_t limit) {
  std::size_t len = 0;
  while (len + 8 <= limit) {
    std::uint64_t x, y;
    std::memcpy(&x, a + len, 8);
    std::memcpy(&y, b + len, 8);
    if (x != y) return len + static_cast<std::size_t>(__builtin_ctzll(x ^ y) >> 3);
    len += 8;
  }
  while (len < limit && a[len] == b[len]) ++len;
  return len;
}

void put_stored(BitWriter& bits, const std::uint8_t* in, std::size_t n, bool final_block) {
  bits.reserve_more(n + 5 * (n / 65535 + 1));
  do {
    const std::size_t part = std::min<std::size_t>(n, 65535);
    const bool last = final_block && part == n;
    bits.put(last ? 1u : 0u, 3);  // BFINAL, BTYPE 00
    bits.align();
    const std::uint16_t len = static_cast<std::uint16_t>(part), nlen = static_cast<std::uint16_t>(~part);
    const std::uint8_t head[4] = {static_cast<std::uint8_t>(len), static_cast<std::uint8_t>(len >> 8), static_cast<std::uint8_t>(nlen),
                                  static_cast<std::uint8_t>(nlen >> 8)};
    bits.bytes(head, 4);
    bits.bytes(in, part);
    in += part, n -= part;
  } while (n > 0);
}

// A block's matches: where each starts, how long it is and at which of the two distances; the
// bytes between are literals.
constexpr std::uint32_t kNear = 1, kFar = 3;
struct Match {
  std::uint32_t at;
  std::uint16_t length;
  bool far;
};

// Counts the literals in[from..to) in four tables in turn (a run of one value does not wait on
// its own count's store).
inline void count_literals(const std::uint8_t* in, std::size_t from, std::size_t to, std::uint32_t (*freq)[256]) {
  std::size_t i = from;
  for (; i + 4 <= to; i += 4) ++freq[0][in[i]], ++freq[1][in[i + 1]], ++freq[2][in[i + 2]], ++freq[3][in[i + 3]];
  for (; i < to; ++i) ++freq[0][in[i]];
}

// Bit k: in[i+k] == in[i+k-d], for k = 0..31.
inline std::uint32_t equal_mask(const std::uint8_t* in, std::size_t i, std::size_t d, __m128i a0, __m128i a1) {
  const __m128i b0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i - d));
  const __m128i b1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i + 16 - d));
  return static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(a0, b0))) |
         static_cast<std::uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(a1, b1))) << 16;
}

// The match at `at` of the two lengths found (0: none): the near one unless the far one is longer
// by more than two bytes (a near match's distance code is the shorter).
inline void take_match(std::size_t at, std::size_t near_len, std::size_t far_len, std::vector<Match>& matches, std::size_t& next) {
  const bool far = far_len > near_len + 2 || near_len < static_cast<std::size_t>(kMinMatch);
  const std::size_t len = far ? far_len : near_len;
  matches.push_back({static_cast<std::uint32_t>(at), static_cast<std::uint16_t>(len), far});
  next = at + len;
}

// The matches of in[from..to) (from >= kFar), greedy: at each position the runs of bytes equal to
// those kNear and kFar before, taken when at least kMinMatch long. Sixteen positions are tested at
// once: a match starts where four bits in a row of a distance's equality mask are set.
void find_matches(const std::uint8_t* in, std::size_t from, std::size_t to, std::vector<Match>& matches, std::uint32_t (*literal_freq)[256]) {
  const auto starts_of = [](std::uint32_t equal) { return equal & equal >> 1 & equal >> 2 & equal >> 3 & 0xFFFFu; };
  std::size_t i = from;
  while (i + 32 <= to) {
    const __m128i a0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i));
    const __m128i a1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i + 16));
    const std::uint32_t near_starts = starts_of(equal_mask(in, i, kNear, a0, a1));
    const std::uint32_t far_starts = starts_of(equal_mask(in, i, kFar, a0, a1));
    if ((near_starts | far_starts) == 0) {
      count_literals(in, i, i + 16, literal_freq);
      i += 16;
      continue;
    }
    const int k = __builtin_ctz(near_starts | far_starts);
    const std::size_t at = i + static_cast<std::size_t>(k), limit = std::min<std::size_t>(kMaxMatch, to - at);
    count_literals(in, i, at, literal_freq);
    take_match(at, near_starts >> k & 1u ? match_length(in + at, in + at - kNear, limit) : 0,
               far_starts >> k & 1u ? match_length(in + at, in + at - kFar, limit) : 0, matches, i);
  }
  while (i < to) {
    const std::size_t limit = std::min<std::size_t>(kMaxMatch, to - i);
    const std::size_t near_len = limit >= kMinMatch ? match_length(in + i, in + i - kNear, limit) : 0;
    const std::size_t far_len = limit >= kMinMatch ? match_length(in + i, in + i - kFar, limit) : 0;
    if (std::max(near_len, far_len) >= static_cast<std::size_t>(kMinMatch)) {
      take_match(i, near_len, far_len, matches, i);
    } else {
      ++literal_freq[0][in[i++]];
    }
  }
}

// One block of input, in[from..to): its matches, their codes, and the block (dynamic Huffman,
// or stored when that is shorter). The first kFar bytes of the input have no match.
void put_block(BitWriter& bits, const std::uint8_t* in, std::size_t from, std::size_t to, bool final_block, std::vector<Match>& matches) {
  const LengthSymbols& ls = length_symbols();
  std::uint32_t literal_freq[4][256] = {};
  matches.clear();
  const std::size_t first = std::max<std::size_t>(from, kFar);
  for (std::size_t i = from; i < std::min(first, to); ++i) ++literal_freq[0][in[i]];
  if (first < to) find_matches(in, first, to, matches, literal_freq);

  std::array<std::uint32_t, kLitLenSymbols> litlen_freq{};
  std::array<std::uint32_t, kDistSymbols> dist_freq{};
  for (int s = 0; s < 256; ++s) litlen_freq[s] = literal_freq[0][s] + literal_freq[1][s] + literal_freq[2][s] + literal_freq[3][s];
  const int dist_sym[2] = {distance_symbol(kNear), distance_symbol(kFar)};
  for (const Match& m : matches) ++litlen_freq[257 + ls.symbol[m.length]], ++dist_freq[dist_sym[m.far]];
  litlen_freq[kEndOfBlock] = 1;

  std::array<std::uint8_t, kLitLenSymbols> litlen_len{};
  std::array<std::uint8_t, kDistSymbols> dist_len{};
  code_lengths(litlen_freq.data(), kLitLenSymbols, kMaxCodeBits, litlen_len.data());
  code_lengths(dist_freq.data(), kDistSymbols, kMaxCodeBits, dist_len.data());
  int hlit = kLitLenSymbols, hdist = kDistSymbols;
  while (hlit > 257 && litlen_len[hlit - 1] == 0) --hlit;
  while (hdist > 1 && dist_len[hdist - 1] == 0) --hdist;

  // The code lengths, run-length coded (16: repeat the previous 3-6 times; 17: 3-10 zeros;
  // 18: 11-138 zeros), over the two tables as one sequence.
  std::array<std::uint8_t, kLitLenSymbols + kDistSymbols> all{};
  std::copy(litlen_len.begin(), litlen_len.begin() + hlit, all.begin());
  std::copy(dist_len.begin(), dist_len.begin() + hdist, all.begin() + hlit);
  const int total = hlit + hdist;
  std::array<std::uint16_t, kLitLenSymbols + kDistSymbols> rle{};  // symbol | extra value << 8
  int rle_count = 0;
  std::array<std::uint32_t, kCodeLenSymbols> cl_freq{};
  const auto push = [&](int symbol, int extra) {
    rle[rle_count++] = static_cast<std::uint16_t>(symbol | extra << 8);
    ++cl_freq[symbol];
  };
  for (int i = 0; i < total;) {
    const std::uint8_t v = all[i];
    int run = 1;
    while (i + run < total && all[i + run] == v) ++run;
    i += run;
    if (v == 0) {
      while (run >= 11) {
        const int r = std::min(run, 138);
        push(18, r - 11), run -= r;
      }
      if (run >= 3) push(17, run - 3), run = 0;
    } else {
      push(v, 0), --run;
      while (run >= 3) {
        const int r = std::min(run, 6);
        push(16, r - 3), run -= r;
      }
    }
    for (; run > 0; --run) push(v, 0);
  }
  std::array<std::uint8_t, kCodeLenSymbols> cl_len{};
  code_lengths(cl_freq.data(), kCodeLenSymbols, kMaxCodeLenBits, cl_len.data());
  int hclen = kCodeLenSymbols;
  while (hclen > 4 && cl_len[kCodeLenOrder[hclen - 1]] == 0) --hclen;

  // The block's size both ways.
  std::uint64_t dynamic_bits = 3 + 5 + 5 + 4 + 3 * static_cast<std::uint64_t>(hclen);
  for (int k = 0; k < rle_count; ++k) {
    const int s = rle[k] & 0xFF;
    dynamic_bits += cl_len[s] + (s == 16 ? 2 : s == 17 ? 3 : s == 18 ? 7 : 0);
  }
  for (int s = 0; s < kLitLenSymbols; ++s) dynamic_bits += static_cast<std::uint64_t>(litlen_freq[s]) * (litlen_len[s] + (s > 256 ? kLengthExtra[s - 257] : 0));
  for (int s = 0; s < kDistSymbols; ++s) dynamic_bits += static_cast<std::uint64_t>(dist_freq[s]) * (dist_len[s] + kDistExtra[s]);
  const std::uint64_t stored_bits = 8 * (static_cast<std::uint64_t>(to - from) + 5 * ((to - from) / 65535 + 1)) + 7;
  if (stored_bits < dynamic_bits) {
    put_stored(bits, in + from, to - from, final_block);
    return;
  }

  std::array<std::uint16_t, kLitLenSymbols> litlen_code{};
  std::array<std::uint16_t, kDistSymbols> dist_code{};
  std::array<std::uint16_t, kCodeLenSymbols> cl_code{};
  canonical_codes(litlen_len.data(), kLitLenSymbols, litlen_code.data());
  canonical_codes(dist_len.data(), kDistSymbols, dist_code.data());
  canonical_codes(cl_len.data(), kCodeLenSymbols, cl_code.data());
  bits.reserve_more((dynamic_bits + 7) / 8 + 16);
  bits.put(final_block ? 1u : 0u, 1);
  bits.put(2, 2);  // BTYPE 10: dynamic Huffman codes
  bits.put(static_cast<std::uint32_t>(hlit - 257), 5);
  bits.put(static_cast<std::uint32_t>(hdist - 1), 5);
  bits.put(static_cast<std::uint32_t>(hclen - 4), 4);
  bits.flush();
  for (int k = 0; k < hclen; ++k) {
    bits.put(cl_len[kCodeLenOrder[k]], 3);
    bits.flush();
  }
  for (int k = 0; k < rle_count; ++k) {
    const int s = rle[k] & 0xFF, extra = rle[k] >> 8;
    bits.put(cl_code[s], cl_len[s]);
    if (s >= 16) bits.put(static_cast<std::uint32_t>(extra), s == 16 ? 2 : s == 17 ? 3 : 7);
    bits.flush();
  }
  // The literals: code | length << 16, three to a flush (at most 45 bits); a match: its length's
  // code and extra bits, then the distance's (at most 48 bits).
  std::array<std::uint32_t, 256> literal{};
  for (int s = 0; s < 256; ++s) literal[s] = litlen_code[s] | static_cast<std::uint32_t>(litlen_len[s]) << 16;
  std::uint64_t dist_bits[2];
  int dist_nbits[2];
  for (int f = 0; f < 2; ++f) {
    const int ds = dist_sym[f];
    dist_bits[f] = dist_code[ds] | static_cast<std::uint64_t>((f ? kFar : kNear) - kDistBase[ds]) << dist_len[ds];
    dist_nbits[f] = dist_len[ds] + kDistExtra[ds];
  }
  const auto put_literals = [&](std::size_t a, std::size_t b) {
    for (; a + 3 <= b; a += 3) {
      const std::uint32_t c0 = literal[in[a]], c1 = literal[in[a + 1]], c2 = literal[in[a + 2]];
      bits.put(c0 & 0xFFFFu, static_cast<int>(c0 >> 16));
      bits.put(c1 & 0xFFFFu, static_cast<int>(c1 >> 16));
      bits.put(c2 & 0xFFFFu, static_cast<int>(c2 >> 16));
      bits.flush();
    }
    for (; a < b; ++a) {
      const std::uint32_t c = literal[in[a]];
      bits.put(c & 0xFFFFu, static_cast<int>(c >> 16));
    }
    bits.flush();
  };
  std::size_t at = from;
  for (const Match& m : matches) {
    put_literals(at, m.at);
    const int s = ls.symbol[m.length];
    bits.put(litlen_code[257 + s] | static_cast<std::uint64_t>(m.length - kLengthBase[s]) << litlen_len[257 + s], litlen_len[257 + s] + kLengthExtra[s]);
    bits.put(dist_bits[m.far], dist_nbits[m.far]);
    bits.flush();
    at = m.at + m.length;
  }
  put_literals(at, to);
  bits.put(litlen_code[kEndOfBlock], litlen_len[kEndOfBlock]);
  bits.flush();
}

}  // namespace

void zlib_compress_fast(const std::uint8_t* in, std::size_t n, std::vector<std::uint8_t>& out) {
  out.push_back(0x78), out.push_back(0x01);  // deflate, 32 KiB window, no dictionary, "fastest"
  BitWriter bits(out);
  std::vector<Match> matches;
  if (n == 0) {
    put_stored(bits, in, 0, true);
  } else {
    for (std::size_t from = 0; from < n; from += kBlockBytes) {
      const std::size_t to = std::min(n, from + kBlockBytes);
      put_block(bits, in, from, to, to == n, matches);
    }
  }
  bits.align();
  bits.finish();
  const std::uint32_t adler = libdeflate_adler32(1, in, n);
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(adler >> shift));
}

ZlibCompressor::ZlibCompressor(int level) {
  if (level == 1) return;
  const int clamped = std::clamp(level, 0, 12);
  libdeflate_ = libdeflate_alloc_compressor(clamped);
  if (!libdeflate_) throw RunError("deflate: cannot allocate libdeflate's compressor at level " + std::to_string(clamped));
}

ZlibCompressor::~ZlibCompressor() {
  if (libdeflate_) libdeflate_free_compressor(libdeflate_);
}

bool ZlibCompressor::compress(const std::uint8_t* in, std::size_t n, std::vector<std::uint8_t>& out) {
  if (!libdeflate_) {
    zlib_compress_fast(in, n, out);
    return true;
  }
  const std::size_t at = out.size();
  out.resize(at + libdeflate_zlib_compress_bound(libdeflate_, n));
  const std::size_t written = libdeflate_zlib_compress(libdeflate_, in, n, out.data() + at, out.size() - at);
  out.resize(at + written);
  return written > 0;
}

}  // namespace skyrender
