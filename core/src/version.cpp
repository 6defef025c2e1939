namespace duet::core {
const char* version() { return DUET_VERSION; }
}  // namespace duet::core
