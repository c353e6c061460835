#include <graspdb/geometry/io/reader.hpp>
#include <graspdb/geometry/io/detail/file_bytes.hpp>
int main() { return 0; }
