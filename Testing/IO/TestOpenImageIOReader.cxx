// SPDX-License-Identifier: BSD-3-Clause
// vtkOpenImageIOReader: images written here with OpenImageIO (OpenEXR float
// of 1 to 4 channels, 8-bit PNG, 16-bit TIFF, Radiance HDR) read back with their size,
// scalar type, channels, values and VTK's row order (row 0 = the image's
// bottom); the committed environment Data/Environments/city.exr; and the
// failures: a missing file, a file that is not an image, an OpenEXR whose
// pixels are cut off (its header alone reads).
#include "FilterEvents.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkOpenImageIOReader.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const int Width = 5;
const int Height = 3;

// Update and UpdateInformation with their status (vtkAlgorithm's are void).
bool Update(vtkAlgorithm* algorithm)
{
  return algorithm->GetExecutive()->Update() != 0;
}

bool UpdateInformation(vtkAlgorithm* algorithm)
{
  return algorithm->GetExecutive()->UpdateInformation() != 0;
}

std::string TestPath(const std::string& name)
{
  std::filesystem::create_directories(LI_IO_TEST_DIR);
  return std::string(LI_IO_TEST_DIR) + "/" + name;
}

// The value of channel c at the file's pixel (x, y), y = 0 the top scanline:
// distinct for every pixel and channel, exact in every type used.
int Code(int x, int y, int c)
{
  return 1 + x + 7 * y + 31 * c;
}

template<typename T>
void Write(const std::string& path,
  int channels,
  OIIO::TypeDesc type,
  const std::vector<T>& pixels,
  bool unassociatedAlpha = false)
{
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(Width, Height, channels, type);
  if (unassociatedAlpha)
  {
    spec.attribute("oiio:UnassociatedAlpha", 1);
  }
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc(OIIO::BaseTypeFromC<T>::value), pixels.data()))
    << out->geterror();
  ASSERT_TRUE(out->close()) << out->geterror();
}

// The file's pixels in scanline order (top first), channel c of (x, y) = f(Code).
template<typename T, typename F>
std::vector<T> Pixels(int channels, F f)
{
  std::vector<T> pixels;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        pixels.push_back(f(Code(x, y, c)));
      }
    }
  }
  return pixels;
}

// Reads path; checks OIIO's format name, the size, type, components and the
// array's name; returns the scalars (null when there are none).
vtkDataArray* Read(vtkOpenImageIOReader* reader,
  const std::string& path,
  const char* format,
  int scalarType,
  int channels)
{
  reader->SetFileName(path.c_str());
  EXPECT_EQ(reader->CanReadFile(path.c_str()), 3) << path;
  EXPECT_TRUE(Update(reader)) << path;
  EXPECT_STREQ(reader->GetFormatName(), format);
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], Width);
  EXPECT_EQ(dims[1], Height);
  EXPECT_EQ(dims[2], 1);
  EXPECT_EQ(image->GetOrigin()[0], 0.0);
  EXPECT_EQ(image->GetOrigin()[1], 0.0);
  EXPECT_EQ(image->GetSpacing()[0], 1.0);
  EXPECT_EQ(image->GetSpacing()[1], 1.0);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  EXPECT_NE(scalars, nullptr);
  if (!scalars)
  {
    return nullptr;
  }
  EXPECT_STREQ(scalars->GetName(), "ImageScalars");
  EXPECT_EQ(scalars->GetDataType(), scalarType);
  EXPECT_EQ(scalars->GetNumberOfComponents(), channels);
  EXPECT_EQ(scalars->GetNumberOfTuples(), Width * Height);
  return scalars;
}

// VTK's point (x, j) holds the file's pixel (x, Height - 1 - j).
int FileRow(int j)
{
  return Height - 1 - j;
}

// How many values of scalars (Width x Height points of `channels`) `wrong`
// rejects; wrong(value, x, fileRow, c) sees the file's pixel (x, fileRow).
int Mismatches(vtkDataArray* scalars,
  int channels,
  const std::function<bool(double value, int x, int fileRow, int c)>& wrong)
{
  int mismatches = 0;
  for (int j = 0; j < Height; ++j)
  {
    for (int x = 0; x < Width; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        mismatches += wrong(scalars->GetComponent(x + Width * j, c), x, FileRow(j), c);
      }
    }
  }
  return mismatches;
}

void ExpectEmpty(vtkOpenImageIOReader* reader)
{
  vtkImageData* image = reader->GetOutput();
  EXPECT_EQ(image->GetNumberOfPoints(), 0);
  EXPECT_EQ(image->GetPointData()->GetNumberOfArrays(), 0);
}

// A failed Update: an error naming the file and carrying OIIO's message, the
// error code set, no output.
void ExpectFailure(vtkOpenImageIOReader* reader,
  const li::testing::EventCounter& events,
  const std::string& path,
  const std::string& oiio)
{
  EXPECT_FALSE(Update(reader));
  EXPECT_GE(events.Errors, 1);
  EXPECT_NE(events.Messages.find("\"" + path + "\""), std::string::npos) << events.Messages;
  EXPECT_NE(events.Messages.find(oiio), std::string::npos) << events.Messages << "\nOIIO: " << oiio;
  EXPECT_NE(reader->GetErrorCode(), 0u);
  ExpectEmpty(reader);
}

// The message OIIO gives for opening path (what the reader must carry).
std::string OpenError(const std::string& path)
{
  auto in = OIIO::ImageInput::open(path);
  EXPECT_FALSE(in) << path << " opens";
  return OIIO::geterror();
}
} // namespace

TEST(OpenImageIOReader, FloatExrOfOneToFourChannels)
{
  for (int channels = 1; channels <= 4; ++channels)
  {
    SCOPED_TRACE(channels);
    const std::string path = TestPath("float" + std::to_string(channels) + ".exr");
    // Quarter steps and negative values: exact floats, not integers, not [0, 1].
    Write(path,
      channels,
      OIIO::TypeDesc::FLOAT,
      Pixels<float>(channels, [](int code) { return 0.25f * static_cast<float>(code) - 3.0f; }));
    vtkNew<vtkOpenImageIOReader> reader;
    vtkDataArray* scalars = Read(reader, path, "openexr", VTK_FLOAT, channels);
    ASSERT_NE(scalars, nullptr);
    const char* names[] = { "R", "G", "B", "A" };
    if (channels > 1)
    {
      for (int c = 0; c < channels; ++c)
      {
        EXPECT_STREQ(scalars->GetComponentName(c), names[c]);
      }
    }
    EXPECT_EQ(
      Mismatches(scalars,
        channels,
        [](double value, int x, int y, int c) { return value != 0.25 * Code(x, y, c) - 3.0; }),
      0);
    // Row 0 is the file's bottom scanline, not its top.
    EXPECT_EQ(scalars->GetComponent(0, 0), 0.25 * Code(0, Height - 1, 0) - 3.0);
    EXPECT_NE(scalars->GetComponent(0, 0), 0.25 * Code(0, 0, 0) - 3.0);
  }
}

TEST(OpenImageIOReader, EightBitPngIsUnsignedCharUnchanged)
{
  const std::string path = TestPath("rgba8.png");
  // Alpha below 255 with colour above it: premultiplying would change the colour.
  auto pixels =
    Pixels<unsigned char>(4, [](int code) { return static_cast<unsigned char>(2 * code + 9); });
  Write(path, 4, OIIO::TypeDesc::UINT8, pixels, true);
  vtkNew<vtkOpenImageIOReader> reader;
  vtkDataArray* scalars = Read(reader, path, "png", VTK_UNSIGNED_CHAR, 4);
  ASSERT_NE(scalars, nullptr);
  EXPECT_STREQ(reader->GetChannelNames(), "R G B A");
  EXPECT_EQ(
    Mismatches(
      scalars, 4, [](double value, int x, int y, int c) { return value != 2 * Code(x, y, c) + 9; }),
    0);
}

TEST(OpenImageIOReader, SixteenBitTiffIsFloatNormalized)
{
  const std::string path = TestPath("rgb16.tif");
  // Codes spread over the 16-bit range, the extremes included.
  auto value = [](int code)
  { return static_cast<std::uint16_t>(code == 1 ? 0 : 65535 - 509 * (code - 2)); };
  Write(path, 3, OIIO::TypeDesc::UINT16, Pixels<std::uint16_t>(3, value));
  vtkNew<vtkOpenImageIOReader> reader;
  vtkDataArray* scalars = Read(reader, path, "tiff", VTK_FLOAT, 3);
  ASSERT_NE(scalars, nullptr);
  // v / 65535 in float: within float rounding (2^-24 relative) of the quotient.
  EXPECT_EQ(Mismatches(scalars,
              3,
              [&](double read, int x, int y, int c)
              { return std::abs(read - value(Code(x, y, c)) / 65535.0) > 6e-8; }),
    0);
  EXPECT_EQ(scalars->GetRange(0)[1], 1.0); // 65535 is 1
  EXPECT_EQ(scalars->GetRange(0)[0], 0.0); // code 1 of (0, 0), channel 0: 0
}

TEST(OpenImageIOReader, RadianceHdrIsFloat)
{
  const std::string path = TestPath("rgb.hdr");
  auto value = [](int code) { return 0.125f * static_cast<float>(code); };
  Write(path, 3, OIIO::TypeDesc::FLOAT, Pixels<float>(3, value));
  vtkNew<vtkOpenImageIOReader> reader;
  vtkDataArray* scalars = Read(reader, path, "hdr", VTK_FLOAT, 3);
  ASSERT_NE(scalars, nullptr);
  // RGBE: an 8-bit mantissa per channel under the pixel's shared exponent, so
  // each channel is within 1/128 of the pixel's largest channel.
  EXPECT_EQ(Mismatches(scalars,
              3,
              [&](double read, int x, int y, int c)
              { return std::abs(read - value(Code(x, y, c))) > value(Code(x, y, 2)) / 128.0; }),
    0);
}

TEST(OpenImageIOReader, CityEnvironment)
{
  const std::string path = std::string(LI_ENVIRONMENTS_DIR) + "/city.exr";
  vtkNew<vtkOpenImageIOReader> reader;
  reader->SetFileName(path.c_str());
  EXPECT_EQ(reader->CanReadFile(path.c_str()), 3);
  ASSERT_TRUE(Update(reader));
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 1024);
  EXPECT_EQ(dims[1], 512);
  EXPECT_EQ(dims[2], 1);
  auto* scalars = vtkFloatArray::SafeDownCast(image->GetPointData()->GetScalars());
  ASSERT_NE(scalars, nullptr);
  EXPECT_EQ(scalars->GetNumberOfComponents(), 3);
  EXPECT_STREQ(reader->GetChannelNames(), "R G B");
  // Every value as OIIO reads it, row r of the file at VTK's row 511 - r
  // (DWAB's lossy compression leaves a few texels slightly below 0: kept).
  auto input = OIIO::ImageInput::open(path);
  ASSERT_TRUE(input) << OIIO::geterror();
  std::vector<float> file(1024 * 512 * 3);
  ASSERT_TRUE(input->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, file.data()))
    << input->geterror();
  vtkIdType notFinite = 0;
  vtkIdType mismatches = 0;
  const float* values = scalars->GetPointer(0);
  for (int j = 0; j < 512; ++j)
  {
    for (int i = 0; i < 1024 * 3; ++i)
    {
      const float value = values[1024 * 3 * j + i];
      notFinite += !std::isfinite(value);
      mismatches += value != file[1024 * 3 * (511 - j) + i];
    }
  }
  EXPECT_EQ(notFinite, 0);
  EXPECT_EQ(mismatches, 0);
  // A sky above a tarmac: the top rows (VTK's last) are brighter than the bottom ones.
  double top = 0.0, bottom = 0.0;
  for (int x = 0; x < 1024; ++x)
  {
    for (int c = 0; c < 3; ++c)
    {
      top += values[3 * (x + 1024 * 500) + c];
      bottom += values[3 * (x + 1024 * 11) + c];
    }
  }
  EXPECT_GT(top, 2.0 * bottom);
}

TEST(OpenImageIOReader, HeaderOnlyInRequestInformation)
{
  // An OpenEXR cut after its header: the information pass reads, the data pass fails.
  const std::string whole = TestPath("whole.exr");
  Write(whole, 3, OIIO::TypeDesc::FLOAT, Pixels<float>(3, [](int code) { return float(code); }));
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = TestPath("cut.exr");
  {
    std::ofstream out(cut, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() - 40));
  }
  vtkNew<vtkOpenImageIOReader> reader;
  reader->SetFileName(cut.c_str());
  auto events = li::testing::Watch(reader);
  ASSERT_TRUE(UpdateInformation(reader));
  EXPECT_EQ(events->Errors, 0) << events->Messages;
  int extent[6];
  reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  EXPECT_EQ(extent[1], Width - 1);
  EXPECT_EQ(extent[3], Height - 1);
  EXPECT_STREQ(reader->GetChannelNames(), "R G B");

  // The pixels fail: OIIO's own message for them, the file named, no output.
  auto input = OIIO::ImageInput::open(cut);
  ASSERT_TRUE(input);
  std::vector<float> pixels(Width * Height * 3);
  EXPECT_FALSE(input->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, pixels.data()));
  const std::string oiio = input->geterror();
  ASSERT_FALSE(oiio.empty());
  ExpectFailure(reader, *events, cut, oiio);
  EXPECT_EQ(events->Errors, 1) << events->Messages;
}

TEST(OpenImageIOReader, MissingFile)
{
  const std::string path = TestPath("no-such-image.exr");
  std::filesystem::remove(path);
  const std::string oiio = OpenError(path);
  ASSERT_FALSE(oiio.empty());
  // After a good read: the earlier image must not survive as the output.
  const std::string good = TestPath("good.exr");
  Write(good, 1, OIIO::TypeDesc::FLOAT, Pixels<float>(1, [](int code) { return float(code); }));
  vtkNew<vtkOpenImageIOReader> reader;
  reader->SetFileName(good.c_str());
  ASSERT_TRUE(Update(reader));
  ASSERT_EQ(reader->GetOutput()->GetNumberOfPoints(), Width * Height);

  reader->SetFileName(path.c_str());
  EXPECT_EQ(reader->CanReadFile(path.c_str()), 0);
  ExpectFailure(reader, *li::testing::Watch(reader), path, oiio);
}

TEST(OpenImageIOReader, NotAnImage)
{
  const std::string path = TestPath("text.exr");
  {
    std::ofstream out(path);
    out << "this is not an OpenEXR file\n";
  }
  const std::string oiio = OpenError(path);
  ASSERT_FALSE(oiio.empty());
  vtkNew<vtkOpenImageIOReader> reader;
  EXPECT_EQ(reader->CanReadFile(path.c_str()), 0);
  reader->SetFileName(path.c_str());
  ExpectFailure(reader, *li::testing::Watch(reader), path, oiio);

  // No file name at all: an error, no output.
  vtkNew<vtkOpenImageIOReader> unnamed;
  auto unnamedEvents = li::testing::Watch(unnamed);
  EXPECT_FALSE(Update(unnamed));
  EXPECT_GE(unnamedEvents->Errors, 1);
  ExpectEmpty(unnamed);
}

TEST(OpenImageIOReader, FileExtensions)
{
  vtkNew<vtkOpenImageIOReader> reader;
  const std::string extensions = std::string(" ") + reader->GetFileExtensions() + " ";
  for (const char* extension : { ".exr", ".hdr", ".tif", ".png", ".jpg" })
  {
    EXPECT_NE(extensions.find(std::string(" ") + extension + " "), std::string::npos)
      << extension << " in " << extensions;
  }
  EXPECT_STREQ(reader->GetDescriptiveName(), "OpenImageIO");

  // Every extension the plugin's reader proxy claims is one OIIO reads here.
  std::ifstream xml(LI_PLUGIN_IO_XML);
  const std::string text((std::istreambuf_iterator<char>(xml)), std::istreambuf_iterator<char>());
  const std::string key = "extensions=\"";
  const std::size_t begin = text.find(key);
  ASSERT_NE(begin, std::string::npos) << LI_PLUGIN_IO_XML;
  const std::size_t end = text.find('"', begin + key.size());
  std::istringstream claimed(text.substr(begin + key.size(), end - begin - key.size()));
  std::string extension;
  int count = 0;
  while (claimed >> extension)
  {
    ++count;
    EXPECT_NE(extensions.find(" ." + extension + " "), std::string::npos)
      << "the reader proxy claims ." << extension << ", which OIIO does not list: " << extensions;
  }
  EXPECT_GT(count, 10);
}
