# `npm run generate`: the protobuf code of src/gen/ from the repository's proto/ (committed; the
# CI build check regenerates it and fails on any difference).
version: v2
inputs:
  - directory: ../proto
    paths:
      - ../proto/hmdposer/v1/pose_tracker.proto
plugins:
  - local: protoc-gen-es
    out: src/gen
    opt:
      - target=js+dts
      - import_extension=js
