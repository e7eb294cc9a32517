# The examples: coil-system specs with their capacity report, and the RodBot closed-loop simulation.
add_subdirectory(coils)
add_subdirectory(rodbot/sim)
