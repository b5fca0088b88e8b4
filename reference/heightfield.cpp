#include "reference/heightfield.h"

namespace neumip::reference {

float Heightfield::at(int i, int j) const {
    i = ((i % size) + size) % size;
    j = ((j % size) + size) % size;
    return heights[size_t(j) * size + i];
}

TriangleMesh heightfieldMesh(const Heightfield& field, float depth, int material) {
    TriangleMesh mesh;
    mesh.material = material;
    const int n = field.size, row = n + 2;
    mesh.vertices.reserve(size_t(row) * row);
    for (int j = -1; j <= n; ++j)
        for (int i = -1; i <= n; ++i)
            mesh.vertices.push_back({(i + 0.5f) / n, (j + 0.5f) / n, (field.at(i, j) - 1.0f) * depth});
    mesh.triangles.reserve(size_t(row - 1) * (row - 1) * 2);
    for (int j = 0; j + 1 < row; ++j)
        for (int i = 0; i + 1 < row; ++i) {
            const unsigned v00 = j * row + i, v10 = v00 + 1, v01 = v00 + row, v11 = v01 + 1;
            // Counter-clockwise seen from +z: the normals point up.
            mesh.triangles.push_back({v00, v10, v11});
            mesh.triangles.push_back({v00, v11, v01});
        }
    return mesh;
}

}  // namespace neumip::reference
