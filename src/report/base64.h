#pragma once
// Base64 (RFC 4648, standard alphabet, padded): how report.html carries its images and film inside
// itself as data: URIs, so that the page copied or mailed alone still shows them.

#include <string>
#include <string_view>

namespace ridersim::report {

/// `bytes` encoded as base64: four characters per three bytes, '='-padded.
std::string base64(std::string_view bytes);

/// A data: URI of `bytes` with the media type `mime` ("image/png", "video/mp4").
std::string dataUri(std::string_view mime, std::string_view bytes);

}  // namespace ridersim::report
