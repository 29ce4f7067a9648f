// The baseline of bench/run_scaling.sh (issue 9): how long assimp takes to load a mesh file and
// weld its vertices (aiProcess_JoinIdenticalVertices), the step every mesh tool starts with.
//   assimp_load FILE     -> one line: "ms=<wall ms> vertices=<n> faces=<n>"
// Exit code 3 when assimp cannot read the file. One load per process, so /usr/bin/time -v around
// it gives assimp's own peak memory.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <chrono>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: assimp_load FILE\n");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(argv[1], aiProcess_JoinIdenticalVertices);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!scene || scene->mNumMeshes == 0) {
    std::fprintf(stderr, "assimp_load: %s: %s\n", argv[1], importer.GetErrorString());
    return 3;
  }
  unsigned long vertices = 0, faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    vertices += scene->mMeshes[m]->mNumVertices;
    faces += scene->mMeshes[m]->mNumFaces;
  }
  std::printf("ms=%.1f vertices=%lu faces=%lu\n", ms, vertices, faces);
  return 0;
}
