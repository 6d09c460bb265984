// Minimal Arm semihosting (SYS_WRITE0, SYS_EXIT through `bkpt 0xab`) and number printing, so the
// bare-metal test needs neither newlib's stdio (which allocates) nor any syscall stubs. qemu's
// -semihosting prints SYS_WRITE0 strings on its stdout and ends with SYS_EXIT's status.
#pragma once

#include <cstdint>

namespace semihosting {

inline int call(int op, const void* arg) {
  register int r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void write(const char* text) { call(0x04, text); }  // SYS_WRITE0

// SYS_EXIT with ADP_Stopped_ApplicationExit: qemu exits with status 0; any other reason gives 1.
[[noreturn]] inline void exit(bool success) {
  call(0x18, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(success ? 0x20026 : 0x20023)));
  for (;;) {
  }
}

// A small line buffer with integer and scientific-notation output (3 significant digits).
class Line {
 public:
  Line& operator<<(const char* s) {
    while (*s && n_ < kSize - 1) buf_[n_++] = *s++;
    return *this;
  }
  Line& operator<<(int v) {
    if (v < 0) {
      *this << "-";
      v = -v;
    }
    char digits[12];
    int k = 0;
    do {
      digits[k++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v > 0 && k < 11);
    while (k > 0 && n_ < kSize - 1) buf_[n_++] = digits[--k];
    return *this;
  }
  // v in d.dde[+-]xx form (v >= 0 expected: errors and sizes).
  Line& sci(double v) {
    if (!(v == v)) return *this << "nan";
    if (v < 0) {
      *this << "-";
      v = -v;
    }
    if (v == 0) return *this << "0";
    if (v > 1e300) return *this << "inf";
    int e = 0;
    while (v >= 10) {
      v /= 10;
      ++e;
    }
    while (v < 1) {
      v *= 10;
      --e;
    }
    int m = static_cast<int>(v * 100 + 0.5);
    if (m >= 1000) {
      m /= 10;
      ++e;
    }
    const char text[] = {static_cast<char>('0' + m / 100), '.', static_cast<char>('0' + m / 10 % 10),
                         static_cast<char>('0' + m % 10), 'e', e < 0 ? '-' : '+', 0};
    *this << text;
    const int ae = e < 0 ? -e : e;
    if (ae < 10) *this << "0";
    return *this << ae;
  }
  void flush() {
    buf_[n_] = 0;
    write(buf_);
    n_ = 0;
  }
  void line() {
    *this << "\n";
    flush();
  }

 private:
  static constexpr int kSize = 160;
  char buf_[kSize];
  int n_ = 0;
};

}  // namespace semihosting
