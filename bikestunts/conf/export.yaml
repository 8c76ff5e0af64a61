# bikestunts-export bike=<name> terrain=<name> rider=<none|adult> out=<file.xml>
# Writes the composed scene as one standalone MJCF file.
defaults:
  - bike: road
  - terrain: flat
  - rider: none
  - sim: default
  - _self_

out: ???            # output path; relative paths resolve against your cwd
