# No rider: the cycle's frame mass stands in for the rider.
kind: none
