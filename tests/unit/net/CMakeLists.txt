unison_add_test(net_test SOURCES udp_transport_test.cpp memory_transport_test.cpp DEPS unison::net)
