# unison::net: the Transport interface, UDP over Boost.Asio and an in-memory switchboard for tests.
# Asio is a private dependency: no public header includes it.
unison_add_library(net
  SOURCES src/endpoint.cpp src/transport.cpp src/udp_transport.cpp src/memory_transport.cpp src/wait.cpp
  DEPS unison::base
  PRIVATE_DEPS Boost::boost Threads::Threads)
