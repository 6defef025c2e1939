namespace duet::scene {
const char* libraryName() { return "duet_scene"; }
}  // namespace duet::scene
