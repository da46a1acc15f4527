#include "csb/robot_emulator/robot_state_packet.h"

#include "csb/hw_bridge/robot_output_conversion.h"

namespace csb::robot_emulator {
namespace {

constexpr float kBatteryCellVoltage = 4.0f;  // V, a charged pack of 12 cells
constexpr float kDcLinkVoltage = 48.0f;      // V
constexpr float kTemperature = 35.0f;        // deg C, drives and electronics warmed up
constexpr uint16_t kDriveEnabled = 0x0637;   // CiA 402 status word: operation enabled

void FillConstantLeg(int first_motor, hw_bridge::CassieLeg* leg) {
  for (int k = 0; k < hw_bridge::kDrivesPerLeg; ++k) {
    hw_bridge::CassieDrive& d = leg->drives[k];
    d.status_word = kDriveEnabled;
    d.drive_temperature = kTemperature;
    d.dc_link_voltage = kDcLinkVoltage;
    d.gear_ratio = static_cast<float>(kMotorGearRatio[first_motor + k]);
  }
}

}  // namespace

hw_bridge::CassieOut MakeRobotStatePacket() {
  hw_bridge::CassieOut p;
  p.target_pc.cpu_temperature = kTemperature;
  p.battery.data_good = 1;
  p.battery.state_of_charge = 0.9f;
  p.battery.voltage.fill(kBatteryCellVoltage);
  p.battery.temperature.fill(kTemperature);
  p.radio.radio_receiver_signal_good = 1;
  p.radio.receiver_medulla_signal_good = 1;
  p.pelvis.vtm_temperature = kTemperature;
  FillConstantLeg(0, &p.left_leg);
  FillConstantLeg(kMotorsPerLeg, &p.right_leg);
  p.is_calibrated = 1;
  return p;
}

void FillRobotStatePacket(const csb::robot_output_t& sensed, const std::array<double, kNumMotors>& torque_limit,
                          const RadioState& radio, bool safe_torque_off, hw_bridge::CassieOut* packet) {
  hw_bridge::FromRobotOutput(sensed, packet);
  for (int m = 0; m < kNumMotors; ++m) {
    hw_bridge::CassieLeg& leg = m < kMotorsPerLeg ? packet->left_leg : packet->right_leg;
    leg.drives[m % kMotorsPerLeg].torque_limit = static_cast<float>(torque_limit[m]);
  }
  packet->radio.channel = radio.channel;
  packet->radio.channel[8] = safe_torque_off ? 0.0f : radio.channel[8];
  packet->radio.radio_receiver_signal_good = radio.signal_good ? 1 : 0;
  packet->radio.receiver_medulla_signal_good = 1;
  ++packet->pelvis.medulla_counter;
  ++packet->left_leg.medulla_counter;
  ++packet->right_leg.medulla_counter;
}

}  // namespace csb::robot_emulator
