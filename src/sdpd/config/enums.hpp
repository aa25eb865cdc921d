#pragma once
// The named choices of a case file as enums. The reader maps a name to its enum once; the engine
// compares enums. Each enum lists its names once, in EnumNames<E>::values, in the order messages and
// docs/case_file.md show them.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sdpd {

enum class Model { Sdpd, Dpd };
enum class KernelType { Lucy, Quintic, WendlandC2, WendlandC4 };
enum class EosType { Ideal, Linear, Tait, VanDerWaals };
enum class NoiseVariates { Gaussian, Uniform };
enum class VelocityInit { Zero, Uniform, TaylorGreen, MaxwellBoltzmann };
enum class LatticeType { Square, Hexagonal, Cubic };
enum class BondStyle { Fene, Harmonic };
enum class ChainPlacement { RandomWalk, Lattice, File };
enum class ViscoelasticModel { OldroydB, Fluctuating };
enum class GradientForm { Corrected, Plain };

template <class E>
struct EnumNames;

template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, std::string_view>, N>;

template <>
struct EnumNames<Model> {
  static constexpr NameTable<Model, 2> values{{{Model::Sdpd, "sdpd"}, {Model::Dpd, "dpd"}}};
};
template <>
struct EnumNames<KernelType> {
  static constexpr NameTable<KernelType, 4> values{{{KernelType::Lucy, "lucy"},
                                                    {KernelType::Quintic, "quintic"},
                                                    {KernelType::WendlandC2, "wendland_c2"},
                                                    {KernelType::WendlandC4, "wendland_c4"}}};
};
template <>
struct EnumNames<EosType> {
  static constexpr NameTable<EosType, 4> values{{{EosType::Ideal, "ideal"},
                                                 {EosType::Linear, "linear"},
                                                 {EosType::Tait, "tait"},
                                                 {EosType::VanDerWaals, "van_der_waals"}}};
};
template <>
struct EnumNames<NoiseVariates> {
  static constexpr NameTable<NoiseVariates, 2> values{
      {{NoiseVariates::Gaussian, "gaussian"}, {NoiseVariates::Uniform, "uniform"}}};
};
template <>
struct EnumNames<VelocityInit> {
  static constexpr NameTable<VelocityInit, 4> values{{{VelocityInit::Zero, "zero"},
                                                      {VelocityInit::Uniform, "uniform"},
                                                      {VelocityInit::TaylorGreen, "taylor_green"},
                                                      {VelocityInit::MaxwellBoltzmann, "maxwell_boltzmann"}}};
};
template <>
struct EnumNames<LatticeType> {
  static constexpr NameTable<LatticeType, 3> values{
      {{LatticeType::Square, "square"}, {LatticeType::Hexagonal, "hexagonal"}, {LatticeType::Cubic, "cubic"}}};
};

template <>
struct EnumNames<BondStyle> {
  static constexpr NameTable<BondStyle, 2> values{{{BondStyle::Fene, "fene"}, {BondStyle::Harmonic, "harmonic"}}};
};
template <>
struct EnumNames<ChainPlacement> {
  static constexpr NameTable<ChainPlacement, 3> values{{{ChainPlacement::RandomWalk, "random_walk"},
                                                        {ChainPlacement::Lattice, "lattice"},
                                                        {ChainPlacement::File, "file"}}};
};
template <>
struct EnumNames<ViscoelasticModel> {
  static constexpr NameTable<ViscoelasticModel, 2> values{
      {{ViscoelasticModel::OldroydB, "oldroyd_b"}, {ViscoelasticModel::Fluctuating, "fluctuating"}}};
};
template <>
struct EnumNames<GradientForm> {
  static constexpr NameTable<GradientForm, 2> values{
      {{GradientForm::Corrected, "corrected"}, {GradientForm::Plain, "plain"}}};
};

template <class E>
std::string_view nameOf(E e) {
  for (const auto& [value, name] : EnumNames<E>::values)
    if (value == e) return name;
  return "?";
}

template <class E>
std::optional<E> enumFromName(std::string_view name) {
  for (const auto& [value, n] : EnumNames<E>::values)
    if (n == name) return value;
  return std::nullopt;
}

template <class E>
std::vector<std::string> enumNames() {
  std::vector<std::string> names;
  for (const auto& entry : EnumNames<E>::values) names.emplace_back(entry.second);
  return names;
}

}  // namespace sdpd
