# The tandem tool: build/bin/tandem (the target is tandem_cli; `tandem` is the library).
tandem_add_program(tandem_cli main.cpp)
target_include_directories(tandem_cli PRIVATE ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/examples/cli)
set_target_properties(tandem_cli PROPERTIES OUTPUT_NAME tandem
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Start-up is part of every answer the tool gives (issue 3: the whole process within Spot's,
# whose start-up alone is 8 ms), and most of it was the dynamic loader: libssl and libcrypto
# (loaded for `--llm` only), libstdc++, and the relocations of a position-independent
# executable (about 13 ms CPU for `tandem dfa a` here, against 3.5 ms for /bin/true).
# So on Linux with GCC or Clang the tool is linked as a plain executable, with libstdc++,
# libgcc and (when its static archives are installed) OpenSSL inside, leaving libc the only
# shared library: 3.5-4 ms. Not for sanitizer builds, whose runtimes want the shared ones.
# A packager who wants the shared libraries (security updates of OpenSSL) and a
# position-independent executable back turns TANDEM_CLI_LEAN_LINK off.
option(TANDEM_CLI_LEAN_LINK "Link the tandem tool for a fast start (libc the only shared library)" ON)
set(tandem_cli_lean_link FALSE)
if(TANDEM_CLI_LEAN_LINK AND CMAKE_SYSTEM_NAME STREQUAL "Linux"
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT TANDEM_SANITIZE)
  set(tandem_cli_lean_link TRUE)
  target_compile_options(tandem_cli PRIVATE -fno-pie)
  target_link_options(tandem_cli PRIVATE -no-pie -static-libstdc++ -static-libgcc
    -Wl,--as-needed -Wl,-O1)
endif()

# `tandem translate --llm URL` and `tandem demo --llm URL` talk to a model server through the
# HTTP adapter of examples/llm_client (OpenSSL, Boost.JSON) when it is built.
if(TARGET tandem_llm_client)
  if(tandem_cli_lean_link)
    # The static archives come first on the link line, so they resolve every OpenSSL
    # symbol and --as-needed drops the shared libraries tandem_llm_client also names.
    find_library(TANDEM_OPENSSL_SSL_STATIC NAMES libssl.a HINTS ${OPENSSL_ROOT_DIR}
      PATH_SUFFIXES lib lib64)
    find_library(TANDEM_OPENSSL_CRYPTO_STATIC NAMES libcrypto.a HINTS ${OPENSSL_ROOT_DIR}
      PATH_SUFFIXES lib lib64)
    mark_as_advanced(TANDEM_OPENSSL_SSL_STATIC TANDEM_OPENSSL_CRYPTO_STATIC)
    if(TANDEM_OPENSSL_SSL_STATIC AND TANDEM_OPENSSL_CRYPTO_STATIC)
      find_package(Threads REQUIRED)
      target_link_libraries(tandem_cli PRIVATE ${TANDEM_OPENSSL_SSL_STATIC}
        ${TANDEM_OPENSSL_CRYPTO_STATIC} ${CMAKE_DL_LIBS} Threads::Threads)
    endif()
  endif()
  target_link_libraries(tandem_cli PRIVATE tandem_llm_client)
endif()
