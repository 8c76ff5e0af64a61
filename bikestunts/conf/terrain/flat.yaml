# Level ground.
kind: flat
name: flat
