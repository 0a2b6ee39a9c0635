/* Specialization of a program to the models a job uses (CLBlast style: defines prepended by
 * the host, host/eval/evaluator.cpp). A specialized build defines FACET_NDF, FACET_MASKING,
 * FACET_FRESNEL, FACET_DIFFUSE and FACET_COMPENSATE as constants, so the compiler folds every
 * switch on them; the generic build leaves them undefined and the IDs come from the kernel
 * arguments ndf, masking, fresnel, diffuse and from params[FACET_P_COMPENSATE]. */
#ifndef FACET_SPECIALIZE_H
#define FACET_SPECIALIZE_H

#ifdef FACET_NDF
#define FACET_NDF_ID FACET_NDF
#define FACET_MASKING_ID FACET_MASKING
#define FACET_FRESNEL_ID FACET_FRESNEL
#define FACET_DIFFUSE_ID FACET_DIFFUSE
#define FACET_COMPENSATE_ID FACET_COMPENSATE
#else
#define FACET_NDF_ID ndf
#define FACET_MASKING_ID masking
#define FACET_FRESNEL_ID fresnel
#define FACET_DIFFUSE_ID diffuse
#define FACET_COMPENSATE_ID (params[FACET_P_COMPENSATE] != R(0.0))
#endif

/* Model sets: a program for a scene that mixes models keeps the run-time switch but only the
 * models it uses, as bit sets FACET_NDF_SET, FACET_MASKING_SET, FACET_FRESNEL_SET (1 << id). */
#ifdef FACET_NDF_SET
#define FACET_USES_NDF(x) ((FACET_NDF_SET >> (x)) & 1)
#define FACET_USES_MASKING(x) ((FACET_MASKING_SET >> (x)) & 1)
#define FACET_USES_FRESNEL(x) ((FACET_FRESNEL_SET >> (x)) & 1)
#else
#define FACET_USES_NDF(x) 1
#define FACET_USES_MASKING(x) 1
#define FACET_USES_FRESNEL(x) 1
#endif

#endif
