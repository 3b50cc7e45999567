# Benchmarks: one line per library (each helper appends its own).
unison_add_benchmark(worldmodel_bench SOURCES worldmodel_bench.cpp DEPS unison::worldmodel unison::test_support)
# core/nn + learning: single-sample MLP inference and one iRprop+ epoch on 300k patterns.
unison_add_benchmark(nn_bench SOURCES nn_bench.cpp DEPS unison::nn unison::learning)
# core/sim: one step of 22 players + ball (target <= 20 us).
unison_add_benchmark(sim_bench SOURCES sim_bench.cpp DEPS unison::sim)
# core/protocol: parse a real see (goal <= 2 us) and sense_body (goal <= 0.5 us), and serialize them.
unison_add_benchmark(protocol_bench SOURCES protocol_bench.cpp DEPS unison::protocol unison::logio)
# core/logio: read the whole HELIOS rcg (6619 shows, gzip), parse and serialize one show.
unison_add_benchmark(logio_bench SOURCES logio_bench.cpp DEPS unison::logio)
# server-mini: one server cycle with 22 players incl. all sensor messages (goal <= 0.2 ms).
unison_add_benchmark(server_bench SOURCES server_bench.cpp DEPS unison::server unison::net)
# agent/predictor: projector inference (goal <= 5 us), eq. 8, features, pattern generation.
unison_add_benchmark(predictor_bench SOURCES predictor_bench.cpp DEPS unison::predictor unison::learning)
# agent: one player's full cycle (parse + world model + decision) on the real transcript (goal p99 <= 2 ms).
unison_add_benchmark(agent_bench SOURCES agent_bench.cpp DEPS unison::player_client unison::logio)
# agent/coordination: one team decision incl. the mental simulation of 10 teammates (goal <= 1 ms), eq. 3/eq. 1, P inference.
unison_add_benchmark(coordination_bench SOURCES coordination_bench.cpp DEPS unison::coordination)
