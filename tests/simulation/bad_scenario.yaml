name: bad
solver: rodbot_mpc
duration: 10
path: {type: circle, radius: 2.0, speed: 3.0}
