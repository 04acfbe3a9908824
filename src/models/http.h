#pragma once
// The one include of cpp-httplib. Debian's libcpp-httplib is a compiled library built with
// OpenSSL, zlib and Brotli support; its pkg-config flags (linked through multimat_core) define
// the matching CPPHTTPLIB_*_SUPPORT macros, without which the class layouts would differ.
#if !defined(CPPHTTPLIB_OPENSSL_SUPPORT)
#error "cpp-httplib must be used with its pkg-config flags (CPPHTTPLIB_OPENSSL_SUPPORT...)"
#endif
#include <httplib.h>
