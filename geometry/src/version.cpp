namespace duet::geometry {
const char* libraryName() { return "duet_geometry"; }
}  // namespace duet::geometry
