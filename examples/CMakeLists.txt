# The examples: coil-system specs with their capacity report, the RodBot closed-loop simulation and the linear
# robot of sequence L in closed loop.
add_subdirectory(coils)
add_subdirectory(rodbot/sim)
add_subdirectory(linear)
