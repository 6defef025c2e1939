namespace duet::planners {
const char* libraryName() { return "duet_planners"; }
}  // namespace duet::planners
