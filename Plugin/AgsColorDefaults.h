// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file AgsColorDefaults.h
 * @brief Run when the plugin loads: virtual faces get a categorical colour map by default.
 */
#ifndef AgsColorDefaults_h
#define AgsColorDefaults_h

/// Adds, below the user's and the site's settings, a categorical colour map for arrays
/// named VirtualFaceId: ParaView reads it when it first colours by that name in a session.
void AgsRegisterColorDefaults();

#endif
