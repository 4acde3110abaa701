# lib/model: see the layer table in README.md (targets are added with the code).
