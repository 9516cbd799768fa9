// SPDX-License-Identifier: MIT
#pragma once
/// \file A scripted HTTP/1.1 server on 127.0.0.1 (an ephemeral port), run in a thread of
/// the test process, for testing the LLM client against real sockets.
///
/// Connection i is answered by `script[min(i, script.size() - 1)]`, which gets the parsed
/// request and writes raw bytes (so it can send chunked bodies, split lines, garbage, or
/// nothing at all). Only loopback; every wait is bounded. With a certificate the server
/// speaks HTTPS (TLS over the same sockets).

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <openssl/pem.h>
#include <openssl/x509v3.h>
#include <poll.h>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>

namespace tandem::test {

namespace net = boost::asio;
using tcp = net::ip::tcp;

struct HttpRequest {
  std::string method;
  std::string target;
  std::vector<std::pair<std::string, std::string>> headers;  // names lower-cased
  std::string body;

  std::string header(std::string_view name) const {
    for (const auto& [k, v] : headers)
      if (k == name) return v;
    return {};
  }
};

using TlsStream = net::ssl::stream<tcp::socket&>;

class Connection {
 public:
  Connection(tcp::socket& socket, TlsStream* tls, const HttpRequest& request,
             const std::atomic<bool>& stopping)
      : socket_(socket), tls_(tls), request_(request), stopping_(stopping) {}

  const HttpRequest& request() const { return request_; }

  /// Writes `bytes`; false when the client has gone.
  bool write(std::string_view bytes) {
    boost::system::error_code ec;
    if (tls_ != nullptr) {
      net::write(*tls_, net::buffer(bytes.data(), bytes.size()), ec);
    } else {
      net::write(socket_, net::buffer(bytes.data(), bytes.size()), ec);
    }
    return !ec;
  }
  /// Writes `bytes` in pieces of `piece` bytes, pausing `gap` between them.
  bool trickle(std::string_view bytes, std::size_t piece, std::chrono::milliseconds gap) {
    for (std::size_t i = 0; i < bytes.size(); i += piece) {
      if (!write(bytes.substr(i, piece))) return false;
      if (gap.count() > 0) std::this_thread::sleep_for(gap);
    }
    return true;
  }
  /// Waits until the client closes the connection (or `max` passes, or the server stops).
  void wait_for_close(std::chrono::milliseconds max) {
    const auto end = std::chrono::steady_clock::now() + max;
    while (std::chrono::steady_clock::now() < end && !stopping_) {
      pollfd p{socket_.native_handle(), POLLIN, 0};
      if (::poll(&p, 1, 20) > 0) {
        char c = 0;
        boost::system::error_code ec;
        const std::size_t n = socket_.read_some(net::buffer(&c, 1), ec);
        if (ec || n == 0) return;
      }
    }
  }

 private:
  tcp::socket& socket_;
  TlsStream* tls_;
  const HttpRequest& request_;
  const std::atomic<bool>& stopping_;
};

/// A complete HTTP/1.1 response with a Content-Length.
inline std::string http_response(unsigned status, std::string_view reason, std::string_view body,
                                 std::string_view extra_headers = "",
                                 std::string_view content_type = "application/json") {
  std::string r = "HTTP/1.1 " + std::to_string(status) + " " + std::string(reason) + "\r\n";
  r += "Content-Type: " + std::string(content_type) + "\r\n";
  r += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  r += std::string(extra_headers);
  r += "Connection: close\r\n\r\n";
  r += std::string(body);
  return r;
}

/// One chunk of a chunked body (an empty `data` is the last chunk).
inline std::string http_chunk(std::string_view data) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string size;
  std::size_t n = data.size();
  do {
    size.insert(size.begin(), hex[n % 16]);
    n /= 16;
  } while (n != 0);
  return size + "\r\n" + std::string(data) + "\r\n";
}

/// A self-signed certificate (EC P-256, one hour either side of now) and its key, as PEM.
struct Certificate {
  std::string cert_pem;
  std::string key_pem;
};

inline std::string read_bio(BIO* bio) {
  std::string out;
  char buf[4096];
  int n = 0;
  while ((n = BIO_read(bio, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  return out;
}

/// A certificate for `san` (an OpenSSL subjectAltName list such as "IP:127.0.0.1").
inline Certificate self_signed_certificate(const char* san) {
  EVP_PKEY* key = EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", "P-256");
  X509* x = X509_new();
  X509_set_version(x, 2);
  ASN1_INTEGER_set(X509_get_serialNumber(x), 1);
  X509_gmtime_adj(X509_getm_notBefore(x), -3600);
  X509_gmtime_adj(X509_getm_notAfter(x), 3600);
  X509_set_pubkey(x, key);
  X509_NAME* name = X509_get_subject_name(x);
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC,
                             reinterpret_cast<const unsigned char*>("tandem test"), -1, -1, 0);
  X509_set_issuer_name(x, name);
  X509V3_CTX v3;
  X509V3_set_ctx_nodb(&v3);
  X509V3_set_ctx(&v3, x, x, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &v3, NID_subject_alt_name, san);
  X509_add_ext(x, ext, -1);
  X509_EXTENSION_free(ext);
  X509_sign(x, key, EVP_sha256());
  Certificate c;
  BIO* bio = BIO_new(BIO_s_mem());
  PEM_write_bio_X509(bio, x);
  c.cert_pem = read_bio(bio);
  BIO_free(bio);
  bio = BIO_new(BIO_s_mem());
  PEM_write_bio_PrivateKey(bio, key, nullptr, nullptr, 0, nullptr, nullptr);
  c.key_pem = read_bio(bio);
  BIO_free(bio);
  X509_free(x);
  EVP_PKEY_free(key);
  return c;
}

class TestServer {
 public:
  using Handler = std::function<void(Connection&)>;

  /// A plain HTTP server; with `certificate`, an HTTPS one.
  explicit TestServer(std::vector<Handler> script, const Certificate* certificate = nullptr)
      : script_(std::move(script)),
        acceptor_(ioc_, tcp::endpoint(net::ip::address_v4::loopback(), 0)) {
    if (certificate != nullptr) {
      tls_ = std::make_unique<net::ssl::context>(net::ssl::context::tls_server);
      tls_->use_certificate(net::buffer(certificate->cert_pem), net::ssl::context::pem);
      tls_->use_private_key(net::buffer(certificate->key_pem), net::ssl::context::pem);
    }
    port_ = acceptor_.local_endpoint().port();
    thread_ = std::thread([this] { serve(); });
  }
  TestServer(const TestServer&) = delete;
  TestServer& operator=(const TestServer&) = delete;

  ~TestServer() {
    stopping_ = true;
    // Wake the blocking accept with a connection of our own.
    boost::system::error_code ec;
    tcp::socket wake(ioc_);
    wake.connect(tcp::endpoint(net::ip::address_v4::loopback(), port_), ec);
    thread_.join();
  }

  unsigned short port() const { return port_; }
  std::string url() const {
    return std::string(tls_ ? "https" : "http") + "://127.0.0.1:" + std::to_string(port_) + "/v1";
  }
  int connections() const { return connections_; }
  /// TLS handshakes that failed (the client refused the certificate, say).
  int failed_handshakes() const { return failed_handshakes_; }
  std::vector<HttpRequest> requests() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return requests_;
  }

 private:
  void serve() {
    while (!stopping_) {
      tcp::socket socket(ioc_);
      boost::system::error_code ec;
      acceptor_.accept(socket, ec);
      if (stopping_) return;
      if (ec) continue;
      std::unique_ptr<TlsStream> tls;
      if (tls_) {
        tls = std::make_unique<TlsStream>(socket, *tls_);
        tls->handshake(net::ssl::stream_base::server, ec);
        if (ec) {
          ++failed_handshakes_;
          continue;
        }
      }
      HttpRequest request;
      if (!(tls ? read_request(*tls, request) : read_request(socket, request))) continue;
      const std::size_t index = static_cast<std::size_t>(connections_.load());
      {
        std::lock_guard<std::mutex> lock(mutex_);
        requests_.push_back(request);
      }
      ++connections_;
      if (!script_.empty()) {
        Connection c(socket, tls.get(), request, stopping_);
        script_[std::min(index, script_.size() - 1)](c);
      }
      if (tls) tls->shutdown(ec);
      socket.shutdown(tcp::socket::shutdown_both, ec);
      socket.close(ec);
    }
  }

  template <class Stream>
  static bool read_request(Stream& socket, HttpRequest& request) {
    net::streambuf buf;
    boost::system::error_code ec;
    const std::size_t header_end = net::read_until(socket, buf, "\r\n\r\n", ec);
    if (ec) return false;
    std::string all(net::buffers_begin(buf.data()), net::buffers_end(buf.data()));
    const std::string head = all.substr(0, header_end);
    std::string rest = all.substr(header_end);
    std::size_t pos = head.find("\r\n");
    const std::string first = head.substr(0, pos);
    const auto sp1 = first.find(' ');
    const auto sp2 = first.find(' ', sp1 + 1);
    request.method = first.substr(0, sp1);
    request.target = first.substr(sp1 + 1, sp2 - sp1 - 1);
    std::size_t content_length = 0;
    while (pos + 2 < head.size()) {
      const auto next = head.find("\r\n", pos + 2);
      const std::string line = head.substr(pos + 2, next - pos - 2);
      pos = next;
      const auto colon = line.find(':');
      if (colon == std::string::npos) continue;
      std::string name = line.substr(0, colon);
      for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      std::string value = line.substr(colon + 1);
      while (!value.empty() && value.front() == ' ') value.erase(value.begin());
      if (name == "content-length") content_length = std::stoul(value);
      request.headers.emplace_back(std::move(name), std::move(value));
    }
    if (rest.size() < content_length) {
      std::string more(content_length - rest.size(), '\0');
      net::read(socket, net::buffer(more), ec);
      if (ec) return false;
      rest += more;
    }
    request.body = rest.substr(0, content_length);
    return true;
  }

  std::vector<Handler> script_;
  net::io_context ioc_;
  tcp::acceptor acceptor_;
  unsigned short port_ = 0;
  std::atomic<bool> stopping_{false};
  std::atomic<int> connections_{0};
  std::atomic<int> failed_handshakes_{0};
  std::unique_ptr<net::ssl::context> tls_;
  mutable std::mutex mutex_;
  std::vector<HttpRequest> requests_;
  std::thread thread_;
};

}  // namespace tandem::test
